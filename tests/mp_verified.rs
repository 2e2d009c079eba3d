//! Multiple precision is correct to a few ulps of its working precision, or says it has no
//! value: never a wrong one. Independent source: reference/needle.tsv (mpmath 1.4.1, outer
//! tanh-sinh quadrature of the inner closed form on the exact binary inputs, at mp.dps 70 and
//! 100, agreeing to 9.6e-36; printed to 35 digits, i.e. to about 2^-116 relative). Needles up to
//! 10¹⁴ long are where the a-priori guard bits of the closed forms fell short (H_{0,1,4} at 64
//! bits was off by a factor of 10⁴, at 53 bits by 2·10⁷ or negative); the verification of
//! `kernels::scale::run` (recompute at 32, 64, … more bits until two values agree) is what the
//! test holds to account, through `radcol eval --batch --prec BITS` with its work limit.

mod common;
use common::{needle_line, needle_rows, run_json_lines};
use rug::Float;

/// Ulps of the working precision (relative error · 2^bits) allowed: the verification asks for
/// agreement within 4; rounding the wider value to the working precision adds half of one.
const MAX_ULPS: f64 = 5.0;

#[test]
fn needle_table_at_53_64_and_100_bits_within_a_few_ulps_or_a_work_limit_error() {
    let rows = needle_rows();
    assert!(rows.len() >= 190, "the table has {} rows", rows.len());
    let input: String = rows.iter().map(|r| needle_line(r)).collect();
    for bits in [53u32, 64, 100] {
        let prec = bits.to_string();
        let out = run_json_lines(&["eval", "--batch", "--prec", &prec], &input);
        assert_eq!(out.len(), rows.len());
        let (mut values, mut worst) = (0, (0.0f64, String::new()));
        for (r, o) in rows.iter().zip(&out) {
            if let Some(e) = o.get("error") {
                let e = e.as_str().unwrap();
                assert!(e.contains("work limit"), "{bits} bits, row {r:?}: {e}");
                continue;
            }
            let v = Float::with_val(256, Float::parse(o["value"].as_str().unwrap()).unwrap());
            let exact = Float::with_val(256, Float::parse(r[8].trim()).unwrap());
            let rel = Float::with_val(256, (v - &exact) / &exact).abs().to_f64();
            let ulps = rel * 2f64.powi(bits as i32);
            if ulps > worst.0 {
                worst = (ulps, r[..8].join(" "));
            }
            values += 1;
        }
        assert!(
            worst.0 <= MAX_ULPS,
            "{bits} bits: {:.3} ulps at {}",
            worst.0,
            worst.1
        );
        // the work limit is for the few points where the closed forms need > P + 1024 bits
        assert!(
            values + 4 >= rows.len(),
            "{bits} bits: only {values} of {} values",
            rows.len()
        );
    }
}

/// A working precision at the work budget's edge must not fail for the Li₂/Cl₂ series tables'
/// own guard bits (issue 11): H_{0,4,4} over a needle (a = 0.0165, b = 5.4e-12, P over its
/// middle at z = 8e-5; the hunt page's find) answered "work limit reached" at 384 bits and
/// above, though 53–300 bits worked: the evaluation at 1408 bits sat inside the cap of
/// P + 1024, and π's hi/lo split for the tables asked for 1440. Independent value: mpmath at
/// 100 and 140 digits (reference/gen_hunt_h.py, see tests/hunt.rs), 40 digits.
#[test]
fn h044_over_a_needle_at_384_to_1024_bits_is_not_a_work_limit() {
    use radcol::kernels::Form;
    use radcol::precision::Precision;
    use radcol::validate::checked::h_mp;
    let v = common::H044_NEEDLE;
    let mpmath = Float::with_val(256, Float::parse(common::H044_NEEDLE_MPMATH).unwrap());
    for bits in [384, 512, 1024] {
        let _g = Precision::set(bits);
        let q = v.map(|x| Float::with_val(bits, x));
        let h = h_mp(0, 4, 4, q, Form::Stable).unwrap_or_else(|e| panic!("{bits} bits: {e}"));
        let e = ((h - &mpmath).abs() / &mpmath).to_f64();
        assert!(e < 1e-39, "{bits} bits: {e:e} from mpmath");
    }
}
