"""The bottom layer, imported by every other layer and importing nothing of the package: the
numerics' failure type (``errors``), the compile lock of the numba kernels (``kernel_lock``), and
the shared pieces of the compiled explicit Runge-Kutta integrators (``ode``: error norm and
step-size control; ``tableaus``: the Butcher tableaus of Dormand-Prince 5(4) and DOP853)."""
