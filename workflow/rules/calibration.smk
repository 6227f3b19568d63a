# Stage: calibration of models whose geometry the book does not give.

# --- solar wing (issue 4) ---
