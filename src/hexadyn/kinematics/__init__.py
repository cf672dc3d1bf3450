"""Where the legs are and how fast they move: rotation, motions, inverse and forward kinematics.

``rotation`` (Rz Ry Rx and the Euler-rate map of the paper's Eq. 10), ``motion``
(:class:`Motion`, :class:`Sinusoid`: poses and their exact derivatives), ``inverse``
(leg vectors, lengths, rates, accelerations, the leg Jacobian and its condition number)
and ``forward`` (leg lengths to pose, batched Newton with a status per sample).

May import: ``model``, the kernels, the boundary helpers and ``errors``.
"""
