//! The `radcol collocate --batch` and `radcol assemble` contracts.

mod common;
use common::*;

#[test]
fn batch_values_and_errors_in_order() {
    let tri = r#""tri":[[0,0,0],[1,0,0],[0,1,0]]"#;
    let input = format!(
        "{{\"p\":[0.2,0.2,1],\"np\":[0,0,-1],{tri}}}\n\
         {{\"p\":[0.2,0.2,0],\"np\":[0,0,1],{tri}}}\n\
         {{\"p\":[0.2,0.2,1],\"np\":[0,0,-1],{tri},\"f\":[1,1,1]}}\n\
         {{\"p\":[0.2,0.2,1],\"np\":[0,0,-1],{tri},\"f\":[1,1,1,1,1,1]}}\n\
         {{\"p\":[0.2,0.2,1],\"np\":[0,0,-1],{tri},\"f\":[1,2]}}\n\
         not json\n\
         {{\"p\":[0.2,0.2,-1],\"np\":[0,0,1],{tri}}}\n"
    );
    let out = run_json_lines(&["collocate", "--batch"], &input);
    assert_eq!(out.len(), 7);
    let v0 = out[0]["value"].as_f64().unwrap();
    assert!(v0 > 0.0 && v0 < std::f64::consts::PI);
    assert!(out[1]["error"].as_str().unwrap().contains("diverges"));
    for k in [2, 3] {
        let v = out[k]["value"].as_f64().unwrap();
        assert!((v - v0).abs() < 1e-12 * v0, "{v} vs {v0}");
    }
    assert!(out[4]["error"].is_string());
    assert!(out[5]["error"].is_string());
    assert_eq!(out[6]["value"].as_f64().unwrap(), 0.0);
}

#[test]
fn assemble_json() {
    for m in ["analytic", "stroud:3"] {
        let out = run_json_lines(
            &[
                "assemble",
                "--model",
                "1",
                "--n",
                "16",
                "--method",
                m,
                "--threads",
                "1",
                "--json",
            ],
            "",
        );
        assert_eq!(out.len(), 1);
        assert_eq!(out[0]["entries"].as_u64().unwrap(), 256);
        assert!(out[0]["seconds"].as_f64().unwrap() >= 0.0);
        assert!(out[0]["sum"].as_f64().unwrap() > 0.0);
    }
}
