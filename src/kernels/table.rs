//! The triangular tables of moments: the slot of (m, n) in a table of all m + n ≤ deg, the
//! table's length, and the scaling of each slot (H_{m,n,p} is homogeneous of degree
//! m + n + 2 − p, [`super::scale`]). A leaf: every route that returns a table uses it.

/// Index of (m, n), m + n ≤ deg, in the triangular tables of this module and
/// [`super::recursion`]: ordered by total degree, then by decreasing m.
pub fn idx(m: u32, n: u32) -> usize {
    let d = (m + n) as usize;
    d * (d + 1) / 2 + n as usize
}

/// The table length for degree ≤ deg.
pub fn table_len(deg: u32) -> usize {
    let d = deg as usize + 1;
    d * (d + 1) / 2
}

/// The scaling of each entry of a table of degree `deg` for power p (order of [`idx`]).
pub(crate) fn table_outs(p: u32, deg: u32) -> Vec<super::scale::Out> {
    (0..=deg)
        .flat_map(|d| (0..=d).map(move |n| super::scale::Out::h(d - n, n, p)))
        .collect()
}
