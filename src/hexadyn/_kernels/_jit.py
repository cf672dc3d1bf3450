"""The numba options every kernel is compiled with (one place)."""

#: ``cache=True``: compiled code is cached on disk next to each module (``__pycache__``);
#: ``error_model="numpy"``: division by zero gives inf/NaN instead of raising;
#: ``nogil=True``: kernels release the GIL.
JIT = dict(cache=True, error_model="numpy", nogil=True)
