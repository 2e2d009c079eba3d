//! GMRES on the collocation system (radiosity::iterative) against the dense LU of
//! radiosity::solve (an independent solver), and the memory estimate against the arithmetic
//! of its parts.

use radcol::paper::models::{PAPER_PATTERN, model};
use radcol::radiosity::iterative::solve_gmres;
use radcol::radiosity::memory::{self, LU_MAX, Solver};
use radcol::radiosity::solve::{SolveError, residual, solve_lu};
use radcol::radiosity::{self, Method};

fn system(k: usize, rho: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let elems = radiosity::mesh(&model(1).unwrap(), k, &PAPER_PATTERN);
    let a = radiosity::assemble(&elems, Method::Analytic);
    let n = elems.len();
    let c = vec![rho / std::f64::consts::PI; n];
    // emission on S1's first half only: a right-hand side that is not an eigenvector
    let e: Vec<f64> = (0..n).map(|i| if i < n / 4 { 1.0 } else { 0.0 }).collect();
    (a, c, e)
}

#[test]
fn gmres_agrees_with_lu() {
    for rho in [0.5, 0.9, 0.999] {
        let (a, c, e) = system(8, rho);
        let lu = solve_lu(&a, &c, &e).unwrap();
        let g = solve_gmres(&a, &c, &e, 1e-13, 1000, None).unwrap();
        let d =
            g.b.iter()
                .zip(&lu)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
        let r = residual(&a, &c, &e, &g.b).unwrap();
        eprintln!(
            "ρ = {rho}: {} products, residual {r:.2e}, |b − b_LU| {d:.2e}, bound {:?}",
            g.matvecs, g.error_bound
        );
        assert!(r <= 1e-13 && (r - g.residual_inf).abs() <= 1e-15);
        assert!(d <= 1e-12, "{d}");
        // the a-posteriori bound holds against LU (to LU's own rounding)
        assert!(d <= g.error_bound.unwrap() + 1e-14);
    }
}

#[test]
fn gmres_without_contraction() {
    // c = 2/π·ρ with ρ = 1.5: ‖K‖∞ ≥ 1 on model 1's rows near the shared edge, no bound;
    // GMRES still solves the (regular) system
    let (a, c, e) = system(4, 1.5);
    let g = solve_gmres(&a, &c, &e, 1e-12, 1000, None).unwrap();
    let lu = solve_lu(&a, &c, &e).unwrap();
    let d =
        g.b.iter()
            .zip(&lu)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
    assert!(d <= 1e-10, "{d}");
    if g.norm >= 1.0 {
        assert!(g.error_bound.is_none());
    }
}

#[test]
fn gmres_bad_input_is_an_error() {
    let (mut a, c, e) = system(2, 0.5);
    a[3] = f64::NAN;
    assert!(matches!(
        solve_gmres(&a, &c, &e, 1e-12, 100, None),
        Err(SolveError::NonFinite {
            what: "A",
            index: 3
        })
    ));
    let (a, c, e) = system(2, 0.5);
    assert!(matches!(
        solve_gmres(&a, &c, &e[..3], 1e-12, 100, None),
        Err(SolveError::Dimension { .. })
    ));
    assert!(solve_gmres(&a, &c, &e, f64::NAN, 100, None).is_err());
    assert!(matches!(
        solve_gmres(&a, &c, &e, 1e-300, 3, None),
        Err(SolveError::NoConvergence { .. })
    ));
}

#[test]
fn memory_need_and_refusal() {
    // 16 384 unknowns: 16384² · 8 bytes = 2 GiB exactly; the plan keeps no per-pair array
    // (O(n): under 1 % of the matrix here)
    let n = memory::need(16384, 16384, Solver::Gmres);
    assert_eq!(n.matrix, 2 << 30);
    assert!(n.plan < (2 << 30) / 100, "{}", n.plan);
    assert!(n.total < (2 << 30) + (40 << 20));
    // LU factors in place: it needs what GMRES needs
    assert_eq!(
        memory::need(1000, 1000, Solver::Lu),
        memory::need(1000, 1000, Solver::Gmres)
    );
    assert_eq!(Solver::Auto.resolve(LU_MAX), Solver::Lu);
    assert_eq!(Solver::Auto.resolve(LU_MAX + 1), Solver::Gmres);
    // refused when it does not fit, with the numbers in the message
    let err = memory::check(65536, 65536, Solver::Auto, Some(8 << 30)).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("matrix 32.00 GiB") && msg.contains("8.00 GiB is available"),
        "{msg}"
    );
    assert!(msg.contains("would fit"), "{msg}");
    // accepted when it fits, or when the machine does not say
    assert!(memory::check(1024, 1024, Solver::Auto, Some(8 << 30)).is_ok());
    assert!(memory::check(1 << 30, 1 << 30, Solver::Auto, None).is_ok());
    // absurd sizes saturate instead of overflowing
    assert_eq!(
        memory::need(usize::MAX, usize::MAX, Solver::Lu).total,
        u64::MAX
    );
    assert!("gmres".parse::<Solver>().is_ok() && "qr".parse::<Solver>().is_err());
}

#[test]
fn pipeline_refuses_before_meshing_and_picks_the_solver() {
    use radcol::paper::models::builtin;
    use radcol::radiosity::{Error, Options, solve};
    // k = 256 on model 1: 262 144 elements, a 512 GiB matrix: refused at once
    let big = builtin(1, 256, false).unwrap();
    assert_eq!(big.element_count().unwrap(), 4 * 256 * 256);
    let opts = Options::default();
    match radcol::radiosity::pipeline::check_memory(&big, &opts) {
        Err(Error::Memory(e)) => assert!(e.to_string().contains("matrix 512.00 GiB")),
        // a machine with more than 576 GiB available accepts it (the check is not the test)
        other => assert!(other.is_ok()),
    }
    // a small scene: element_count matches the mesh; auto = LU, gmres on request agrees
    let small = builtin(1, 4, false).unwrap();
    assert_eq!(
        small.element_count().unwrap(),
        small.mesh().unwrap().elements.len()
    );
    let lu = solve(&small, &opts).unwrap();
    assert_eq!(lu.solver, "lu");
    let g = solve(
        &small,
        &Options {
            solver: Solver::Gmres,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(g.solver, "gmres");
    assert!(g.residual_inf <= 1e-12);
    let d = g
        .values
        .iter()
        .zip(&lu.values)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(d <= 1e-12, "{d}");
}
