//! A scene built in Rust and solved through the library's one call, radcol::radiosity::solve:
//! a closed unit cube, every face with ρ = 0.3 and emission 1. In a closed scene of uniform ρ
//! and E the exact radiosity is E/(1 − ρ) everywhere (the view factors from any point sum to
//! 1), an independent check of the whole pipeline: meshing, the plan, exact visibility, the
//! analytic collocation integrals and the solve.
//!
//!     cargo run --release --example user_scene

use radcol::radiosity::scene::{MeshRule, Scene, Surface};
use radcol::radiosity::{self, Options};

fn face(name: &str, vertices: [[f64; 3]; 4]) -> Surface {
    Surface {
        name: name.into(),
        vertices: vertices.to_vec(),
        normal: None, // right-hand rule of the vertex order: each face looks into the cube
        rho: 0.3,
        emission: 1.0,
        k: None,
        h: None,
    }
}

fn main() {
    let scene = Scene {
        name: "closed unit cube".into(),
        surfaces: vec![
            face(
                "floor",
                [[0., 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 1., 0.]],
            ),
            face(
                "ceiling",
                [[0., 0., 1.], [0., 1., 1.], [1., 1., 1.], [1., 0., 1.]],
            ),
            face(
                "south",
                [[0., 0., 0.], [0., 0., 1.], [1., 0., 1.], [1., 0., 0.]],
            ),
            face(
                "north",
                [[0., 1., 0.], [1., 1., 0.], [1., 1., 1.], [0., 1., 1.]],
            ),
            face(
                "west",
                [[0., 0., 0.], [0., 1., 0.], [0., 1., 1.], [0., 0., 1.]],
            ),
            face(
                "east",
                [[1., 0., 0.], [1., 0., 1.], [1., 1., 1.], [1., 1., 0.]],
            ),
        ],
        mesh: MeshRule {
            k: 4,
            ..MeshRule::default()
        },
    };
    let sol = radiosity::solve(&scene, &Options::default()).expect("a valid closed scene");
    let exact = 1.0 / (1.0 - 0.3);
    let worst = sol
        .values
        .iter()
        .map(|b| (b - exact).abs() / exact)
        .fold(0.0, f64::max);
    println!(
        "{}: {} elements, residual {:.2e}, plan + assembly {:.3} s, solve {:.3} s",
        scene.name,
        sol.meshed.elements.len(),
        sol.residual_inf,
        sol.seconds.plan_and_assemble,
        sol.seconds.solve
    );
    for s in &sol.surfaces {
        println!(
            "  {:<8} area {:.3}  mean radiosity {:.15}",
            s.name, s.area, s.mean
        );
    }
    println!("exact E/(1 − ρ) = {exact:.15}; worst relative error {worst:.2e}");
    assert!(worst < 1e-10, "the closed cube must reproduce E/(1 − ρ)");
}
