import numpy as np


def closest_rotations(S):
    """Rotations R maximising trace(R S) for a stack of 3 x 3 matrices S: (k, 3, 3) -> (k, 3, 3).

    With S = U diag(s) V^T, R = V diag(1, 1, det(V U^T)) U^T (the polar
    rotation; the sign flip keeps det R = +1, Kabsch 1976).
    """
    U, _, Vt = np.linalg.svd(S)
    d = np.sign(np.linalg.det(np.matmul(Vt.transpose(0, 2, 1), U.transpose(0, 2, 1))))
    d[d == 0] = 1
    Vt[:, 2, :] *= d[:, None]
    return np.matmul(Vt.transpose(0, 2, 1), U.transpose(0, 2, 1))
