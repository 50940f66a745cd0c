//! `drape collect`: a worker left waiting by its shards is told so.

use crate::run_ok_with_stderr;

#[test]
fn collect_says_when_its_shards_leave_a_worker_waiting() {
    let dir = std::env::temp_dir().join(format!("drape-collect-shards-{}", std::process::id()));
    let collect = |shard_size: &str, out: &std::path::Path| {
        run_ok_with_stderr(
            &[
                "collect",
                "--scene",
                "rope",
                "--samples",
                "33",
                "--traj-len",
                "2",
                "--workers",
                "2",
                "--seed",
                "1",
                "--shard-size",
                shard_size,
                "--out",
            ],
            out,
        )
    };
    // 11 trajectories in shards of 8 and 3: one worker collects 8 while the other waits
    let (stdout, stderr) = collect("8", &dir.join("uneven"));
    assert!(stdout.contains("11 trajectories"), "{stdout}");
    assert!(
        stderr.contains("busy only 69 %") && stderr.contains("`--shard-size 6`"),
        "no note of the waiting worker: {stderr}"
    );
    // shards of 6 and 5 are as even as 11 gets: no note
    let (_, stderr) = collect("6", &dir.join("even"));
    assert!(!stderr.contains("--shard-size"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}
