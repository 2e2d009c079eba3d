//! `panels::fits` (the dry subdivision count) against the route it predicts: `integrate` with
//! the same budget succeeds exactly where `fits` says so, and `gauss_moments_near` returns
//! what an unbudgeted `integrate` gives (independent route: the wet subdivision itself).
use radcol::kernels::h2::gauss_moments_near;
use radcol::kernels::panels::{PIECE_RATIO, Weights, fits, integrate};
use radcol::kernels::table::table_len;
use radcol::verify::rng::SplitMix64;
use radcol::verify::sweep::{REGIONS, sample};

#[test]
fn fits_agrees_with_integrate() {
    let (mut yes, mut no) = (0, 0);
    for (ri, r) in REGIONS.iter().enumerate() {
        let mut rng = SplitMix64::new(0xf175 + ri as u64);
        for _ in 0..40 {
            let q = sample(*r, &mut rng).query();
            for budget in [16usize, 128] {
                let mut acc = vec![0.0; table_len(4)];
                let ok = integrate(&q, 4, Weights::Table(4), PIECE_RATIO, budget, &mut acc);
                assert_eq!(fits(&q, PIECE_RATIO, budget), ok, "{q:?} budget {budget}");
                let near = gauss_moments_near(&q, 4, 4, budget);
                assert_eq!(near.is_some(), ok);
                if let Some(v) = near {
                    assert_eq!(v, acc, "{q:?}");
                    yes += 1;
                } else {
                    no += 1;
                }
            }
        }
    }
    assert!(
        yes > 0 && no > 0,
        "both outcomes exercised: {yes} fit, {no} not"
    );
}
