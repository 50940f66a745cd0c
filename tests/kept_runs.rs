//! The stability claims of the docs are backed by kept run files of the size they claim: each
//! row names the file, the dynamics it ran, and what the docs say of it (random actions,
//! divergences, actions with a layer through another). A claim grown past its file, or a file
//! cut or lost, fails here.

use std::path::PathBuf;

/// One claim and the kept run that backs it.
struct Claim {
    /// The run file (JSON lines, one episode each), from the repository root.
    file: &'static str,
    /// The env id (with a candidate change, as the run was made before it was registered).
    env: &'static str,
    /// Random actions run.
    actions: u64,
    /// Actions after which the cloth had a layer through another.
    layer_crossings: u64,
    /// The doc that makes the claim, and a phrase of the claim.
    doc: (&'static str, &'static str),
}

const CLAIMS: [Claim; 6] = [
    Claim {
        file: "docs/perf-runs/2026-12-16-v1-cloth/stability-v0.jsonl",
        env: "drape/SmoothCloth-v0",
        actions: 1_000,
        layer_crossings: 0,
        doc: (
            "docs/testing.md",
            "cloth -v0\n1,000 random actions, 0 divergences",
        ),
    },
    Claim {
        file: "docs/perf-runs/2026-12-16-v1-cloth/stability-v1.jsonl",
        env: "drape/SmoothCloth-v1",
        actions: 10_000,
        layer_crossings: 0,
        doc: (
            "docs/testing.md",
            "cloth -v1 10,000 random actions, 0 divergences, no layer through another",
        ),
    },
    Claim {
        file: "docs/perf-runs/2026-12-20-settle-8ms/stability-v2.jsonl",
        env: "drape/SmoothCloth-v2",
        actions: 10_000,
        layer_crossings: 2,
        doc: (
            "docs/environments.md",
            "no divergence in\n  10,000 random pulls, but one layer through another after 2 of them",
        ),
    },
    Claim {
        file: "docs/perf-runs/2026-12-20-v3/stability-v2-5ms.jsonl",
        env: "drape/SmoothCloth-v2+timestep-5ms",
        actions: 10_000,
        layer_crossings: 0,
        doc: (
            "docs/environments.md",
            "(0.924), and no divergence and no layer through another in\n  10,000 random pulls",
        ),
    },
    Claim {
        file: "docs/perf-runs/2026-12-21-v3/stability-v3-it25.jsonl",
        env: "drape/SmoothCloth-v3+iterations-25",
        actions: 10_000,
        layer_crossings: 0,
        doc: (
            "docs/environments.md",
            "(0.932), and no divergence and no layer through another in 10,000 random pulls",
        ),
    },
    Claim {
        file: "docs/perf-runs/2026-12-25-v5-stability/stability-v5.jsonl",
        env: "drape/SmoothCloth-v5",
        actions: 10_000,
        layer_crossings: 8,
        doc: (
            "docs/environments.md",
            "no divergence in 10,000 random\n  pulls, yet one layer through another after 8 of them",
        ),
    },
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn every_stability_claim_has_a_kept_run_of_its_size() {
    for claim in &CLAIMS {
        let text = std::fs::read_to_string(root().join(claim.file))
            .unwrap_or_else(|e| panic!("{}: {e}", claim.file));
        let (mut actions, mut diverged, mut crossings) = (0u64, 0u64, 0u64);
        for (k, line) in text.lines().enumerate() {
            let row: serde_json::Value = serde_json::from_str(line)
                .unwrap_or_else(|e| panic!("{} line {}: {e}", claim.file, k + 1));
            assert_eq!(row["env"], claim.env, "{} line {}", claim.file, k + 1);
            actions += row["actions"].as_u64().unwrap();
            diverged += u64::from(row["diverged"].as_bool().unwrap());
            crossings += row["actions_with_layer_crossings"].as_u64().unwrap();
        }
        assert_eq!(actions, claim.actions, "{}: random actions", claim.file);
        assert_eq!(diverged, 0, "{}: divergences", claim.file);
        assert_eq!(
            crossings, claim.layer_crossings,
            "{}: actions with a layer through another",
            claim.file
        );
        let (doc, phrase) = claim.doc;
        let doc_text = std::fs::read_to_string(root().join(doc)).unwrap();
        assert!(
            doc_text.contains(phrase),
            "{doc} no longer says {phrase:?}: update the claim and this table together"
        );
    }
}
