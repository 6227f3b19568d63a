"""Input shaping (book chapter 5): shaper constraints and the slew of the rotating-wing spacecraft."""
