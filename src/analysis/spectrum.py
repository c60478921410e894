"""Hardy's microscopic stress in Fourier space, Eq. (hardy), and its spherical components.

For a periodic cell of side L and area A = L^2, at k = 2 pi n / L (n a pair of integers),

    sigma_ab(k) = (1/2A) sum_{i != j} F_ij^a r_ij^b (e^{-ik.r_i} - e^{-ik.r_j}) / (i k.r_ij)
                = -(1/A) sum_contacts F^a r^b  int_0^1 ds e^{-ik.(r_i - s r_ij)}          (1)

(each contact appears twice in the ordered sum, with the same summand; r_j is the image
r_i - r_ij, which changes nothing on the reciprocal lattice).  At k = 0 this is the
mean stress -(1/A) sum F^a r^b, whose first spherical component is the virial pressure.
Spherical components, Eq. (stress):

    sigma1 = -(s_xx + s_yy)/2,  sigma2 = (s_xx - s_yy)/2,
    sigma3 = (s_xy + s_yx)/2,   sigma4 = (s_xy - s_yx)/2.

Two evaluations:

* :func:`hardy_spectrum_direct` sums (1) in closed form, contact by contact: the reference.
* :func:`hardy_spectrum_nufft` takes the branch integral in (1) at Gauss-Legendre nodes,
  which turns the sum into a type-1 non-uniform FFT over the points r_i - s_q r_ij
  (FINUFFT); the number of nodes follows from the requested tolerance and the largest
  |k.r_ij| on the grid, and FINUFFT is asked for the same tolerance.

The right-hand side of Eq. (div), the Fourier transform of the grains' net contact forces
F_i = sum_j F_ij,

    f_a(k) = (1/A) sum_i F_i^a e^{-ik.r_i}  =  i k_b sigma_ab(k),                        (2)

is :func:`net_force_spectrum`: it vanishes in a balanced packing, and where it does not
it is the divergence of the stress computed independently of the stress.
"""

from __future__ import annotations

import math

import numpy as np

from formats.spectrum import Spectrum

from .network import ContactNetwork


def wavenumbers(n_max: int, box_length: float) -> np.ndarray:
    """k = 2 pi n / L for n = -n_max .. n_max [radians per length]."""
    if n_max < 0:
        raise ValueError(f"n_max = {n_max} must be >= 0")
    return 2.0 * np.pi * np.arange(-n_max, n_max + 1) / box_length


def spherical_strengths(network: ContactNetwork) -> np.ndarray:
    """Per-contact weights of the four components, (4, Nc): -(1/A) times
    (-(Fx rx + Fy ry)/2, (Fx rx - Fy ry)/2, (Fx ry + Fy rx)/2, (Fx ry - Fy rx)/2)."""
    f, r = network.force, network.branch
    fxrx, fyry = f[:, 0] * r[:, 0], f[:, 1] * r[:, 1]
    fxry, fyrx = f[:, 0] * r[:, 1], f[:, 1] * r[:, 0]
    s = np.stack([-(fxrx + fyry), fxrx - fyry, fxry + fyrx, fxry - fyrx]) * 0.5
    return -s / network.area


def _branch_factor(x: np.ndarray) -> np.ndarray:
    """g(x) = int_0^1 e^{isx} ds = (e^{ix} - 1)/(ix), with g(0) = 1."""
    out = np.ones_like(x, dtype=complex)
    nz = np.abs(x) > 1e-8
    out[nz] = np.expm1(1j * x[nz]) / (1j * x[nz])
    small = ~nz  # series to second order keeps full precision near 0
    out[small] = 1.0 + 0.5j * x[small] - x[small] ** 2 / 6.0
    return out


def hardy_spectrum_direct(network: ContactNetwork, n_max: int, chunk: int = 2**22) -> Spectrum:
    """Eq. (hardy) summed exactly over contacts, in blocks of wavevectors (reference)."""
    k = wavenumbers(n_max, network.box_length)
    strengths = spherical_strengths(network)
    origin, branch = network.origin, network.branch
    m = len(k)
    values = np.zeros((4, m, m), dtype=complex)
    rows = max(1, chunk // max(1, m * network.n_contacts))
    for start in range(0, m, rows):
        kx = k[start:start + rows, None, None]
        ky = k[None, :, None]
        phase = np.exp(-1j * (kx * origin[:, 0] + ky * origin[:, 1]))
        factor = phase * _branch_factor(kx * branch[:, 0] + ky * branch[:, 1])
        values[:, start:start + rows] = np.einsum("ac,xyc->axy", strengths, factor)
    return Spectrum(values=values, k=k, box_length=network.box_length)


def gauss_legendre_nodes(max_argument: float, tolerance: float) -> int:
    """Fewest Gauss-Legendre nodes q whose remainder bound for int_0^1 e^{isx} ds,
    |x|^(2q) (q!)^4 / ((2q+1) ((2q)!)^3), is below ``tolerance`` for |x| <= max_argument."""
    for q in range(1, 200):
        log_bound = (2 * q * math.log(max(max_argument, 1e-300)) + 4 * math.lgamma(q + 1)
                     - math.log(2 * q + 1) - 3 * math.lgamma(2 * q + 1))
        if log_bound < math.log(tolerance):
            return q
    raise ValueError(f"no Gauss-Legendre rule reaches {tolerance} for |k.r| up to {max_argument}")


def hardy_spectrum_nufft(network: ContactNetwork, n_max: int, tolerance: float,
                         threads: int = 1) -> Spectrum:
    """Eq. (hardy) via Gauss-Legendre nodes on each branch and a type-1 NUFFT.

    The four real components are packed into two complex transforms (sigma1 + i sigma2,
    sigma3 + i sigma4) and separated with the Hermitian symmetry of real sources."""
    if not 0 < tolerance < 1:
        raise ValueError(f"tolerance {tolerance} must lie in (0, 1)")
    k = wavenumbers(n_max, network.box_length)
    m = len(k)
    kmax = float(np.abs(k).max()) * math.sqrt(2.0)
    rmax = float(np.max(np.hypot(network.branch[:, 0], network.branch[:, 1])))
    q = gauss_legendre_nodes(kmax * rmax, 0.1 * tolerance)
    nodes, weights = np.polynomial.legendre.leggauss(q)
    s, w = 0.5 * (nodes + 1.0), 0.5 * weights  # on [0, 1]
    points = network.origin[None, :, :] - s[:, None, None] * network.branch[None, :, :]  # (q, Nc, 2)
    strengths = spherical_strengths(network)  # (4, Nc)
    packed = np.stack([strengths[0] + 1j * strengths[1], strengths[2] + 1j * strengths[3]])  # (2, Nc)
    c = (w[None, :, None] * packed[:, None, :]).reshape(2, -1)
    values = _type1_of_real_pairs(points.reshape(-1, 2), network.box_length, c, m, tolerance, threads)
    return Spectrum(values=values, k=k, box_length=network.box_length)


def _type1_of_real_pairs(points: np.ndarray, box_length: float, packed: np.ndarray, m: int, tolerance: float,
                         threads: int = 1) -> np.ndarray:
    """sum_j w_j e^{-ik.r_j}, k = 2 pi n / L on the m x m grid of n, for T pairs of real
    weights packed as w = a + i b, ``packed`` (T, Np), at the ``points`` r_j (Np, 2): a
    type-1 NUFFT (FINUFFT), unpacked by the Hermitian symmetry of real sources into
    (2T, m, m), the transforms of a_1, b_1, a_2, b_2, ..."""
    import finufft

    scale = 2.0 * np.pi / box_length
    x = np.mod(np.ascontiguousarray(points[:, 0] * scale), 2.0 * np.pi)
    y = np.mod(np.ascontiguousarray(points[:, 1] * scale), 2.0 * np.pi)
    f = finufft.nufft2d1(x, y, np.ascontiguousarray(packed), (m, m), eps=tolerance, isign=-1, modeord=0,
                         nthreads=threads)
    mirrored = np.conj(f[:, ::-1, ::-1])
    values = np.empty((2 * len(packed), m, m), dtype=complex)
    values[0::2] = 0.5 * (f + mirrored)
    values[1::2] = -0.5j * (f - mirrored)
    return values


def net_force_spectrum(network: ContactNetwork, n_max: int, tolerance: float | None = None) -> np.ndarray:
    """f_a(k) of (2), the net contact force density in Fourier space [force/length^2],
    (2, M, M) complex for a = x, y on the grid of :func:`wavenumbers`: a direct sum when
    ``tolerance`` is None, else a type-1 NUFFT (FINUFFT) at that relative tolerance."""
    k = wavenumbers(n_max, network.box_length)
    force = network.net_force() / network.area  # (N, 2)
    positions = network.positions
    if tolerance is None:
        phase = np.exp(-1j * (k[:, None, None] * positions[None, None, :, 0]
                              + k[None, :, None] * positions[None, None, :, 1]))  # (M, M, N)
        return np.einsum("xyn,na->axy", phase, force)
    if not 0 < tolerance < 1:
        raise ValueError(f"tolerance {tolerance} must lie in (0, 1)")
    return _type1_of_real_pairs(positions, network.box_length, (force[:, 0] + 1j * force[:, 1])[None], len(k),
                                tolerance)
