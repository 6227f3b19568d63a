# Stage: closed- and open-loop simulations.

# --- spacecraft with rotating wings (issue 4) ---

# --- smart beam and vibration control (issue 3) ---
