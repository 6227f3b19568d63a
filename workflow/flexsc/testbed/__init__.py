"""Digital twin of the air-bearing testbed of book chapter 7 (instrument models and the
discrete-time hardware-in-the-loop simulation).  A numerics layer beside ``control``."""
