# Stage: system models assembled from component models (spacecraft with rotating wings).

# --- spacecraft with rotating wings (issue 4) ---
