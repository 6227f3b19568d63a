# Stage: controller synthesis.

# --- smart beam and vibration control (issue 3) ---
