use radcol::radiosity::{
    Diagonals,
    degree1_tables::{model2_row, model3_row},
};
fn main() {
    let kmax: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(4);
    for which in ["t3", "t4", "t5", "t6"] {
        let mut k = 1;
        while k <= kmax {
            let t = std::time::Instant::now();
            let r = match which {
                "t3" => model2_row(0.5, k, &[Diagonals::Main, Diagonals::Checker0], 0.5),
                "t4" => model2_row(0.9, k, &[Diagonals::Main, Diagonals::Checker0], 0.5),
                "t5" => model3_row(k, false, Diagonals::Main, 0.5),
                _ => model3_row(k, true, Diagonals::Main, 0.5),
            }
            .unwrap();
            println!(
                "{which} n {} N {} e1 {:.4e} einf {:.4e} t {:.2}s (asm {:.2} em {:.2} sol {:.2}) res {:.1e}",
                r.n,
                r.unknowns,
                r.e1,
                r.einf,
                t.elapsed().as_secs_f64(),
                r.t_assemble,
                r.t_emission,
                r.t_solve,
                r.residual
            );
            k *= 2;
        }
    }
}
