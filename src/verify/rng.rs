//! A small deterministic generator (SplitMix64) for sweeps and reference cases, so that a
//! sweep names its seed and is reproduced exactly on any machine; and the random polygon
//! pairs the view-factor tests and bench draw with it ([`SplitMix64::convex_polygon`],
//! [`SplitMix64::plane_frame`], [`place_facing`]).

#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// Log-uniform in [lo, hi), lo > 0.
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
    /// A point uniform in the cube [−s, s)³.
    pub fn v3(&mut self, s: f64) -> [f64; 3] {
        [self.range(-s, s), self.range(-s, s), self.range(-s, s)]
    }
    /// A random unit vector (rejection from the cube: |v| in (0.1, 1), then normalised).
    pub fn dir(&mut self) -> [f64; 3] {
        loop {
            let v = self.v3(1.0);
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n < 1.0 {
                return [v[0] / n, v[1] / n, v[2] / n];
            }
        }
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.uniform() * n as f64) as usize % n.max(1)
    }
    /// k points on the unit circle at sorted uniform angles: a convex polygon, counter-clockwise.
    pub fn convex_polygon(&mut self, k: usize) -> Vec<[f64; 2]> {
        let mut ang: Vec<f64> = (0..k)
            .map(|_| self.range(0.0, std::f64::consts::TAU))
            .collect();
        ang.sort_by(f64::total_cmp);
        ang.iter().map(|t| [t.cos(), t.sin()]).collect()
    }
    /// An orthonormal pair (u, v) spanning a random plane: u a random direction, v a second one
    /// made orthogonal to it; `None` (draw again) when the second lies within 0.1 of ±u.
    pub fn plane_frame(&mut self) -> Option<([f64; 3], [f64; 3])> {
        let (u, w) = (self.dir(), self.dir());
        let d = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
        let mut v: [f64; 3] = std::array::from_fn(|i| w[i] - d * u[i]);
        let nv = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if nv < 0.1 {
            return None;
        }
        v.iter_mut().for_each(|x| *x /= nv);
        Some((u, v))
    }
}

/// Polygon `b` (planar coordinates) placed at `off + s·(p₀u + p₁v)` so that it and `a` (in the
/// plane z = 0, normal +z) lie wholly in front of each other, `b`'s vertex order turned so its
/// right-hand normal faces `a`; `None` when they do not (`b` touching or below z = 0, or `a`
/// straddling `b`'s plane).
pub fn place_facing(
    a: &[[f64; 3]],
    b: &[[f64; 2]],
    (u, v): ([f64; 3], [f64; 3]),
    s: f64,
    off: [f64; 3],
) -> Option<Vec<[f64; 3]>> {
    let mut b: Vec<[f64; 3]> = b
        .iter()
        .map(|p| std::array::from_fn(|i| off[i] + s * (p[0] * u[i] + p[1] * v[i])))
        .collect();
    if b.iter().any(|q| q[2] <= 0.0) {
        return None;
    }
    let nb = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let side = |p: &[f64; 3]| (0..3).map(|i| (p[i] - b[0][i]) * nb[i]).sum::<f64>();
    if a.iter().all(|p| side(p) < 0.0) {
        b.reverse();
    } else if !a.iter().all(|p| side(p) > 0.0) {
        return None;
    }
    Some(b)
}

/// A random pair of convex polygons wholly in front of each other: A (`sides.0` vertices) in
/// z = 0 inscribed in the unit circle, B (`sides.1`) scaled log-uniformly in `scale`, turned to
/// a random orientation and moved off by (±1, ±1, d), d log-uniform in `dist` (the pairs of
/// `docs/viewfactors.md` and of the view-factor benches and tests).
pub fn facing_pair(
    rng: &mut SplitMix64,
    sides: (usize, usize),
    scale: (f64, f64),
    dist: (f64, f64),
) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    facing_pair_with(rng, |_| sides, scale, dist)
}

/// [`facing_pair`] with the numbers of vertices drawn by `sides` at each try.
pub fn facing_pair_with(
    rng: &mut SplitMix64,
    sides: impl Fn(&mut SplitMix64) -> (usize, usize),
    scale: (f64, f64),
    dist: (f64, f64),
) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    loop {
        let (ka, kb) = sides(rng);
        let a: Vec<[f64; 3]> = rng
            .convex_polygon(ka)
            .iter()
            .map(|p| [p[0], p[1], 0.0])
            .collect();
        let Some(frame) = rng.plane_frame() else {
            continue;
        };
        let s = rng.log_range(scale.0, scale.1);
        let off = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.log_range(dist.0, dist.1),
        ];
        if let Some(b) = place_facing(&a, &rng.convex_polygon(kb), frame, s, off) {
            return (a, b);
        }
    }
}
