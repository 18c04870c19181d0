//! The extension records of issue 12 (X1, X2: the exact contact law and Kalker's
//! non-steady factors against Part 2's laws, `docs/model/exact_law.md` §8): they evaluate
//! without error, meet their criteria, and are not among the 67 records of Part 2.

use wheelrail_checks::{claims, evaluate_extensions, extension_claims, Ctx, Status};

#[test]
fn extension_records_evaluate_and_meet_their_criteria() {
    let ctx = Ctx::new();
    let checks = evaluate_extensions(&ctx);
    let ids: Vec<&str> = checks.iter().map(|c| c.id.as_str()).collect();
    assert_eq!(ids, ["X1", "X2"]);
    for (c, r) in checks.iter().zip(extension_claims()) {
        println!("{}: {}", c.id, c.ours);
        assert!(
            !c.reason.starts_with("evaluation error"),
            "{}: {}",
            c.id,
            c.reason
        );
        assert_eq!(
            c.status,
            Status::Pass,
            "{}: {} ({})",
            c.id,
            c.reason,
            c.ours
        );
        assert!(!claims().any(|x| x.id == r.id));
        for k in ["(+,−)", "(+,+)", "(−,−)", "(−,+)"] {
            assert!(c
                .number(&format!(
                    "agree_{}_{k}",
                    if c.id == "X1" { "high_spin" } else { "kalker" }
                ))
                .is_some());
        }
    }
}
