//! OctoMap's single-precision math (`octomath::Vector3`, `Quaternion`, `Pose6D`, 1.9.7
//! `src/math/*.cpp`; docs/octomap-compat.md §8 and §11.3), reproduced bit for bit: the f32
//! point type of every octree operation and the pose arithmetic of the `.graph` tools.
//!
//! Entry points: [`Point3f`] with [`Vector3`] (`add`, `sub`, `dot`, `norm`, `normalize`,
//! `rotate_ip`, `rotate_ip_as_debian`, …), [`deg2rad`], [`Quaternion`] (`from_rpy`, the Hamilton
//! product `a * b`, `rotate`, `norm`, `normalize`, `conj`/`inv`, `to_euler`) and [`Pose6D`]
//! (`from_xyz_rpy`, `transform`, `inv`, composition `a * b`).
//!
//! Exactness: every expression is evaluated in the precision and order OctoMap's C++ uses on
//! x86-64 (SSE2, no FMA): f32 operations stay f32, mixed ones widen to f64 first, sums run left to
//! right, and `sin`/`cos`/`atan2`/`sqrt` are std's f64 functions (the platform libm, glibc on the
//! reference platform). Rust never contracts `a * b + c` into an FMA, and nothing here calls
//! `mul_add`, so these results match liboctomath's bits (tests: `tests/graph_io/pose_vectors.rs`,
//! 516 cases of every operation generated with the library). One exception is a compiler
//! artefact of Debian's binary, not OctoMap's code: see [`Vector3::rotate_ip_as_debian`].

/// A point in OctoMap's single precision (`octomath::Vector3`): x, y, z in metres.
pub type Point3f = [f32; 3];

/// OctoMap's `octomath::Vector3` operations on a [`Point3f`] (x, y, z in m, or roll, pitch, yaw).
pub trait Vector3: Sized {
    /// Component-wise f32 sum (`operator+`).
    fn add(self, other: Self) -> Self;
    /// Component-wise f32 difference (`operator-`).
    fn sub(self, other: Self) -> Self;
    /// Negation (unary `operator-`).
    fn neg(self) -> Self;
    /// Each component times `s` in f32 (`operator*(float)`).
    fn scale(self, s: f32) -> Self;
    /// Cross product `self × other` in f32.
    fn cross(self, other: Self) -> Self;
    /// `x·x' + y·y' + z·z'` computed in f32, returned widened to f64 (`dot`).
    fn dot(self, other: Self) -> f64;
    /// `x² + y² + z²` computed in f32, returned widened to f64 (`norm_sq`).
    fn norm_sq(self) -> f64;
    /// f64 square root of [`Vector3::norm_sq`] (`norm`).
    fn norm(self) -> f64;
    /// Divides each component by `(f32) norm()` when the norm is > 0 (`normalize`).
    fn normalize(&mut self);
    /// A normalised copy (`normalized`).
    fn normalized(self) -> Self;
    /// Euclidean distance: component differences in f32, squares and sum in f64 (`distance`).
    fn distance(self, other: Self) -> f64;
    /// Rotates in place by pitch about y, then yaw about z, then roll about x (rad), each axis
    /// computed in f64 from the f32 components and rounded back to f32: `rotate_IP` as its source
    /// reads. This reproduces upstream's stored data (`spherical_scan.graph`, all 10,201 points).
    fn rotate_ip(&mut self, roll: f64, pitch: f64, yaw: f64);
    /// `rotate_IP` as Debian's liboctomath 1.9.7 binary computes it on x86-64: GCC 12 (-O2)
    /// keeps two intermediates in f64 — x after the pitch step feeds the yaw step's x unrounded,
    /// and y after the yaw step feeds the roll step unrounded. It differs from
    /// [`Vector3::rotate_ip`] by an ULP or a few in about a quarter of all cases (2,768 of the
    /// spherical scan's 10,201 points); use it to reproduce outputs of Debian's tools and tests.
    fn rotate_ip_as_debian(&mut self, roll: f64, pitch: f64, yaw: f64);
}

impl Vector3 for Point3f {
    fn add(self, o: Self) -> Self {
        [self[0] + o[0], self[1] + o[1], self[2] + o[2]]
    }
    fn sub(self, o: Self) -> Self {
        [self[0] - o[0], self[1] - o[1], self[2] - o[2]]
    }
    fn neg(self) -> Self {
        [-self[0], -self[1], -self[2]]
    }
    fn scale(self, s: f32) -> Self {
        [self[0] * s, self[1] * s, self[2] * s]
    }
    fn cross(self, o: Self) -> Self {
        [
            self[1] * o[2] - self[2] * o[1],
            self[2] * o[0] - self[0] * o[2],
            self[0] * o[1] - self[1] * o[0],
        ]
    }
    fn dot(self, o: Self) -> f64 {
        f64::from(self[0] * o[0] + self[1] * o[1] + self[2] * o[2])
    }
    fn norm_sq(self) -> f64 {
        self.dot(self)
    }
    #[inline]
    fn norm(self) -> f64 {
        self.norm_sq().sqrt()
    }
    fn normalize(&mut self) {
        let len = self.norm();
        if len > 0.0 {
            let len = len as f32;
            *self = [self[0] / len, self[1] / len, self[2] / len];
        }
    }
    #[inline]
    fn normalized(mut self) -> Self {
        self.normalize();
        self
    }
    fn distance(self, o: Self) -> f64 {
        let d = self.sub(o).map(f64::from);
        (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
    }
    fn rotate_ip(&mut self, roll: f64, pitch: f64, yaw: f64) {
        let (x, z) = (f64::from(self[0]), f64::from(self[2]));
        self[0] = (z * pitch.sin() + x * pitch.cos()) as f32;
        self[2] = (z * pitch.cos() - x * pitch.sin()) as f32;
        let (x, y) = (f64::from(self[0]), f64::from(self[1]));
        self[0] = (x * yaw.cos() - y * yaw.sin()) as f32;
        self[1] = (x * yaw.sin() + y * yaw.cos()) as f32;
        let (y, z) = (f64::from(self[1]), f64::from(self[2]));
        self[1] = (y * roll.cos() - z * roll.sin()) as f32;
        self[2] = (y * roll.sin() + z * roll.cos()) as f32;
    }
    fn rotate_ip_as_debian(&mut self, roll: f64, pitch: f64, yaw: f64) {
        let [x, y, z] = self.map(f64::from);
        let (sp, cp, sy, cy) = (pitch.sin(), pitch.cos(), yaw.sin(), yaw.cos());
        let x1 = z * sp + x * cp; // kept in f64 for the next x …
        let z1 = f64::from((z * cp - x * sp) as f32);
        let y1 = f64::from(x1 as f32) * sy + y * cy; // … but rounded for y; y1 stays f64
        self[0] = (x1 * cy - y * sy) as f32;
        self[1] = (y1 * roll.cos() - z1 * roll.sin()) as f32;
        self[2] = (y1 * roll.sin() + z1 * roll.cos()) as f32;
    }
}

/// OctoMap's `DEG2RAD(x)`: `x * 0.01745329251994329575` in f64.
pub fn deg2rad(degrees: f64) -> f64 {
    #[allow(clippy::excessive_precision)] // the macro's literal, digit for digit
    const DEG2RAD: f64 = 0.01745329251994329575;
    degrees * DEG2RAD
}

/// OctoMap's `octomath::Quaternion` in f32: `w` is OctoMap's `u()` (the scalar part).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    /// Scalar part (OctoMap's `u`).
    pub w: f32,
    /// First vector component.
    pub x: f32,
    /// Second vector component.
    pub y: f32,
    /// Third vector component.
    pub z: f32,
}

impl Default for Quaternion {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// `std::max(0., v)`: `0 < v ? v : 0` (NaN gives 0).
fn max0(v: f64) -> f64 {
    if 0.0 < v {
        v
    } else {
        0.0
    }
}

impl Quaternion {
    /// The identity rotation (1, 0, 0, 0).
    pub const IDENTITY: Quaternion = Quaternion {
        w: 1.0,
        x: 0.0,
        y: 0.0,
        z: 0.0,
    };

    /// A quaternion from its four components (scalar first).
    pub const fn new(w: f32, x: f32, y: f32, z: f32) -> Self {
        Quaternion { w, x, y, z }
    }

    /// `Quaternion(roll, pitch, yaw)`: builds R = Rz(yaw)·Ry(pitch)·Rx(roll) in f64, then takes
    /// each component from the matrix diagonal (`sqrt(max(0, 1 ± m00 ± m11 ± m22)) / 2`), the
    /// vector part signed by the off-diagonal differences; each cast to f32.
    pub fn from_rpy(roll: f64, pitch: f64, yaw: f64) -> Self {
        let (sr, sp, sy) = (roll.sin(), pitch.sin(), yaw.sin());
        let (cr, cp, cy) = (roll.cos(), pitch.cos(), yaw.cos());
        let m = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        let half_sqrt = |v: f64| (max0(v).sqrt() / 2.0) as f32;
        let w = half_sqrt(1.0 + m[0][0] + m[1][1] + m[2][2]);
        let x = half_sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
        let y = half_sqrt(1.0 - m[0][0] + m[1][1] - m[2][2]);
        let z = half_sqrt(1.0 - m[0][0] - m[1][1] + m[2][2]);
        let signed = |a: f32, d: f64| if d >= 0.0 { a.abs() } else { -a.abs() };
        Quaternion {
            w,
            x: signed(x, m[2][1] - m[1][2]),
            y: signed(y, m[0][2] - m[2][0]),
            z: signed(z, m[1][0] - m[0][1]),
        }
    }

    /// `norm()`: the f32 squares summed in f64, square root, cast to f32.
    pub fn norm(&self) -> f32 {
        let mut n = 0.0f64;
        for c in [self.w, self.x, self.y, self.z] {
            n += f64::from(c * c);
        }
        n.sqrt() as f32
    }

    /// `normalize()`: divides each component by [`Quaternion::norm`] when it is > 0.
    pub fn normalize(&mut self) {
        let len = self.norm();
        if len > 0.0 {
            *self = Quaternion::new(self.w / len, self.x / len, self.y / len, self.z / len);
        }
    }

    /// A normalised copy (`normalized()`).
    pub fn normalized(mut self) -> Self {
        self.normalize();
        self
    }

    /// The conjugate (w, −x, −y, −z).
    pub fn conj(&self) -> Self {
        Quaternion::new(self.w, -self.x, -self.y, -self.z)
    }

    /// OctoMap's `Quaternion::inv()`: the conjugate, *not* normalised (the exact inverse only
    /// for unit quaternions).
    pub fn inv(&self) -> Self {
        self.conj()
    }

    /// `rotate(v) = (q * (0, v)) * q.inv()`, the vector part.
    pub fn rotate(&self, v: Point3f) -> Point3f {
        let q = *self * Quaternion::new(0.0, v[0], v[1], v[2]) * self.inv();
        [q.x, q.y, q.z]
    }

    /// `toEuler()`: (roll, pitch, yaw) in rad, via the f64 rotation matrix of `q / |q|`.
    pub fn to_euler(&self) -> Point3f {
        let n = f64::from(self.norm());
        let s = if n > 0.0 { 2.0 / (n * n) } else { 0.0 };
        let (w, x, y, z) = (
            f64::from(self.w),
            f64::from(self.x),
            f64::from(self.y),
            f64::from(self.z),
        );
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let (wx, wy, wz) = (w * xs, w * ys, w * zs);
        let (xx, xy, xz) = (x * xs, x * ys, x * zs);
        let (yy, yz, zz) = (y * ys, y * zs, z * zs);
        let (m00, m22) = (1.0 - (yy + zz), 1.0 - (xx + yy));
        let (m10, m20, m21) = (xy + wz, xz - wy, yz + wx);
        let roll = m21.atan2(m22) as f32;
        let pitch = (-m20).atan2((m21 * m21 + m22 * m22).sqrt()) as f32;
        let yaw = m10.atan2(m00) as f32;
        [roll, pitch, yaw]
    }
}

impl std::ops::Mul for Quaternion {
    type Output = Quaternion;
    /// The Hamilton product in f32, with OctoMap's term order (left to right):
    /// w = w1w2 − x1x2 − y1y2 − z1z2, x = y1z2 − y2z1 + w1x2 + w2x1,
    /// y = z1x2 − z2x1 + w1y2 + w2y1, z = x1y2 − x2y1 + w1z2 + w2z1.
    fn mul(self, o: Quaternion) -> Quaternion {
        let a = self;
        Quaternion {
            w: a.w * o.w - a.x * o.x - a.y * o.y - a.z * o.z,
            x: a.y * o.z - o.y * a.z + a.w * o.x + o.w * a.x,
            y: a.z * o.x - o.z * a.x + a.w * o.y + o.w * a.y,
            z: a.x * o.y - o.x * a.y + a.w * o.z + o.w * a.z,
        }
    }
}

/// OctoMap's `octomath::Pose6D`: a translation (m) and a rotation, both f32.
///
/// As a transform it maps child-frame points into the parent frame
/// (`point_in_parent = pose.transform(point_in_child)`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose6D {
    /// Translation (m).
    pub trans: Point3f,
    /// Rotation (not necessarily normalised: OctoMap stores what it is given).
    pub rot: Quaternion,
}

impl Pose6D {
    /// The identity pose.
    pub const IDENTITY: Pose6D = Pose6D {
        trans: [0.0; 3],
        rot: Quaternion::IDENTITY,
    };

    /// A pose from its translation (m) and rotation.
    pub const fn new(trans: Point3f, rot: Quaternion) -> Self {
        Pose6D { trans, rot }
    }

    /// `Pose6D(x, y, z, roll, pitch, yaw)`: translation in m, rotation via
    /// [`Quaternion::from_rpy`] (rad).
    pub fn from_xyz_rpy(x: f32, y: f32, z: f32, roll: f64, pitch: f64, yaw: f64) -> Self {
        Pose6D {
            trans: [x, y, z],
            rot: Quaternion::from_rpy(roll, pitch, yaw),
        }
    }

    /// `transform(v) = rot.rotate(v) + trans`.
    pub fn transform(&self, v: Point3f) -> Point3f {
        self.rot.rotate(v).add(self.trans)
    }

    /// `inv()`: rot' = rot.inv().normalized(), trans' = rot'.rotate(−trans).
    pub fn inv(&self) -> Self {
        let rot = self.rot.inv().normalized();
        Pose6D {
            trans: rot.rotate(self.trans.neg()),
            rot,
        }
    }
}

impl std::ops::Mul for Pose6D {
    type Output = Pose6D;
    /// Composition `a * b`: rot = (a.rot * b.rot).normalized(),
    /// trans = a.rot.rotate(b.trans) + a.trans.
    fn mul(self, other: Pose6D) -> Pose6D {
        let rot = self.rot * other.rot;
        let trans = self.rot.rotate(other.trans).add(self.trans);
        Pose6D {
            trans,
            rot: rot.normalized(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_rotate_ip_vector() {
        // rotate_IP(π, 1, 0.1) of (1, 1, 1), as docs/octomap-compat.md §11.3 defines it.
        let mut v: Point3f = [1.0, 1.0, 1.0];
        v.rotate_ip(std::f64::consts::PI, 1.0, 0.1);
        assert_eq!(v, [1.2750367, -1.1329513, 0.30116868]);
        // Debian's binary rounds x one ULP higher here (0x3fa33468, from liboctomath itself).
        let mut d: Point3f = [1.0, 1.0, 1.0];
        d.rotate_ip_as_debian(std::f64::consts::PI, 1.0, 0.1);
        assert_eq!(d.map(f32::to_bits), [0x3fa33468, 0xbf91048c, 0x3e9a32c8]);
        assert_eq!(deg2rad(180.0), std::f64::consts::PI);
    }

    #[test]
    fn identity_is_neutral() {
        let p = Pose6D::from_xyz_rpy(1.0, -2.0, 0.5, 0.3, -0.2, 1.1);
        assert_eq!(Pose6D::IDENTITY * p, p);
        assert_eq!(Quaternion::from_rpy(0.0, 0.0, 0.0), Quaternion::IDENTITY);
        assert_eq!(Pose6D::IDENTITY.transform([1.0, 2.0, 3.0]), [1.0, 2.0, 3.0]);
    }

    #[test]
    fn inverse_undoes_transform() {
        let p = Pose6D::from_xyz_rpy(1.0, -2.0, 0.5, 0.3, -0.2, 1.1);
        let q = p.inv().transform(p.transform([0.3, 0.4, -5.0]));
        assert!(q.distance([0.3, 0.4, -5.0]) < 1e-5, "{q:?}");
        let e = (p * p.inv()).rot;
        assert!(
            (e.w - 1.0).abs() < 1e-6 && e.x.abs() < 1e-6 && e.z.abs() < 1e-6,
            "{e:?}"
        );
    }

    #[test]
    fn euler_round_trip() {
        let q = Quaternion::from_rpy(0.3, -0.2, 1.1);
        let rpy = q.to_euler();
        for (a, b) in rpy.iter().zip([0.3f32, -0.2, 1.1]) {
            assert!((a - b).abs() < 1e-6, "{rpy:?}");
        }
    }

    #[test]
    fn vector_helpers() {
        let v: Point3f = [3.0, 4.0, 0.0];
        assert_eq!(v.norm(), 5.0);
        assert_eq!(v.normalized(), [0.6, 0.8, 0.0]);
        assert_eq!(v.cross([0.0, 0.0, 1.0]), [4.0, -3.0, 0.0]);
        let mut zero: Point3f = [0.0; 3];
        zero.normalize();
        assert_eq!(zero, [0.0; 3]);
        let mut q = Quaternion::new(0.0, 0.0, 0.0, 0.0);
        q.normalize();
        assert_eq!(q, Quaternion::new(0.0, 0.0, 0.0, 0.0));
    }
}
