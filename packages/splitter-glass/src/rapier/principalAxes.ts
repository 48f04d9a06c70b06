// The principal axes of an inertia tensor: what rapier's mass properties
// take (moments along axes, the axes as a rotation of the body's frame).

/** A tensor's eigenvalues and eigenvectors as rapier wants them. */
export interface PrincipalAxes {
  /** The principal moments of inertia, kg·m² (≥ 0). */
  readonly moments: { x: number; y: number; z: number };
  /** The rotation of the body's frame whose x, y, z axes are the principal
   * axes of `moments.x`, `.y`, `.z` (a unit quaternion). */
  readonly frame: { x: number; y: number; z: number; w: number };
}

/**
 * The principal axes of the symmetric tensor given as `Ixx, Iyy, Izz, Ixy,
 * Ixz, Iyz` at `t[at .. at + 6]` (the engine's order: the tensor's entries,
 * kg·m²), by cyclic Jacobi rotations (exact for the in-plane tensors of
 * slabs after one rotation, a few sweeps for any tensor).
 */
export function principalAxes(t: ArrayLike<number>, at = 0): PrincipalAxes {
  const [xx, yy, zz, xy, xz, yz] = [0, 1, 2, 3, 4, 5].map((k) => t[at + k]!) as [number, number, number, number, number, number];
  const a = [
    [xx, xy, xz],
    [xy, yy, yz],
    [xz, yz, zz],
  ] as number[][];
  const v = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ] as number[][];
  const scale = Math.abs(xx) + Math.abs(yy) + Math.abs(zz);
  for (let sweep = 0; sweep < 32; sweep++) {
    const off = Math.abs(a[0]![1]!) + Math.abs(a[0]![2]!) + Math.abs(a[1]![2]!);
    if (!(off > 1e-15 * scale)) break;
    for (const [p, q] of [[0, 1], [0, 2], [1, 2]] as const) {
      const apq = a[p]![q]!;
      if (apq === 0) continue;
      // The rotation in the (p, q) plane that zeroes a[p][q].
      const theta = (a[q]![q]! - a[p]![p]!) / (2 * apq);
      const tan = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(tan * tan + 1);
      const s = tan * c;
      for (const m of [a, v]) {
        for (let k = 0; k < 3; k++) {
          const [mp, mq] = [m[k]![p]!, m[k]![q]!];
          m[k]![p] = c * mp - s * mq;
          m[k]![q] = s * mp + c * mq;
        }
      }
      for (let k = 0; k < 3; k++) {
        const [pk, qk] = [a[p]![k]!, a[q]![k]!];
        a[p]![k] = c * pk - s * qk;
        a[q]![k] = s * pk + c * qk;
      }
    }
  }
  // A right-handed frame (a rotation): flip the third axis if need be.
  const det =
    v[0]![0]! * (v[1]![1]! * v[2]![2]! - v[2]![1]! * v[1]![2]!) -
    v[0]![1]! * (v[1]![0]! * v[2]![2]! - v[2]![0]! * v[1]![2]!) +
    v[0]![2]! * (v[1]![0]! * v[2]![1]! - v[2]![0]! * v[1]![1]!);
  if (det < 0) for (let k = 0; k < 3; k++) v[k]![2] = -v[k]![2]!;
  const moments = { x: Math.max(0, a[0]![0]!), y: Math.max(0, a[1]![1]!), z: Math.max(0, a[2]![2]!) };
  return { moments, frame: quaternionOf(v) };
}

/** The unit quaternion of rotation matrix `m` (rows of columns). */
function quaternionOf(m: number[][]): { x: number; y: number; z: number; w: number } {
  const [m00, m01, m02] = m[0] as [number, number, number];
  const [m10, m11, m12] = m[1] as [number, number, number];
  const [m20, m21, m22] = m[2] as [number, number, number];
  const trace = m00 + m11 + m22;
  let q: [number, number, number, number];
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    q = [(m21 - m12) * s, (m02 - m20) * s, (m10 - m01) * s, 0.25 / s];
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    q = [0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s];
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    q = [(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    q = [(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s];
  }
  const n = Math.hypot(...q);
  return { x: q[0] / n, y: q[1] / n, z: q[2] / n, w: q[3] / n };
}

/** `I⁻¹ · l` for the tensor of `axes` (kg·m²) and a vector `l` in the
 * body's frame: the angular velocity (rad/s) an angular impulse `l`
 * (N·m·s) gives a body at rest. Zero moments give zero. */
export function inverseInertiaTimes(axes: PrincipalAxes, l: { x: number; y: number; z: number }): { x: number; y: number; z: number } {
  const { frame: q, moments } = axes;
  const local = rotate({ x: -q.x, y: -q.y, z: -q.z, w: q.w }, l);
  const inv = (m: number): number => (m > 0 ? 1 / m : 0);
  return rotate(q, { x: local.x * inv(moments.x), y: local.y * inv(moments.y), z: local.z * inv(moments.z) });
}

/** `v` rotated by unit quaternion `q`. */
export function rotate(
  q: { x: number; y: number; z: number; w: number },
  v: { x: number; y: number; z: number },
): { x: number; y: number; z: number } {
  // v + 2 q × (q × v + w v)
  const cx = q.y * v.z - q.z * v.y + q.w * v.x;
  const cy = q.z * v.x - q.x * v.z + q.w * v.y;
  const cz = q.x * v.y - q.y * v.x + q.w * v.z;
  return { x: v.x + 2 * (q.y * cz - q.z * cy), y: v.y + 2 * (q.z * cx - q.x * cz), z: v.z + 2 * (q.x * cy - q.y * cx) };
}
