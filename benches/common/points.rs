//! The query points the kernel benches share (`kernels`, `h2`), so that their timings are of
//! the same inputs.

use radcol::kernels::Query;

/// Points typical of collocation: near above the element, beside it, and far from it.
pub fn points() -> [(&'static str, Query<f64>); 6] {
    [
        ("inside", Query::new(2.0, 1.0, 1.5, 0.3, 0.5)),
        ("outside", Query::new(2.0, 1.0, 3.0, -1.0, 0.2)),
        ("small-z", Query::new(2.0, 1.0, 3.0, -1.0, 1e-9)),
        ("far", Query::new(2.0, 1.0, 30.0, 12.0, 5.0)),
        // a needle (b/a = 1e-6) seen from 4 widths above its middle
        ("thin-near", Query::new(1.0, 1e-6, 0.5, 2.5e-7, 4e-6)),
        // beside the small-angle vertex of a thin-ish triangle, within a width of it
        (
            "beside-wedge",
            Query::new(0.93, 0.048, 0.00076, -0.0165, 4.3e-6),
        ),
    ]
}
