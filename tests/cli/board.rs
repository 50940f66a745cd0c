//! docs/leaderboard.md's boards are generated: each block between `<!-- board: drape
//! leaderboard ARGS -->` and `<!-- end board -->` is what that command makes of its records,
//! word for word. `DRAPE_BLESS_BOARD=1 cargo test --workspace --test cli board` rewrites the
//! blocks from the records instead (after a new board of record is run).

use crate::leaderboard_page;

const OPEN: &str = "<!-- board: drape leaderboard ";
const CLOSE: &str = "<!-- end board -->";

/// `drape leaderboard`'s page as a section of docs/leaderboard.md: without its own title, its
/// headings one level down.
fn as_section(page: &str) -> String {
    let mut lines: Vec<String> = page
        .lines()
        .skip_while(|l| l.starts_with("# ") || l.is_empty())
        .map(|l| {
            if l.starts_with('#') {
                format!("#{l}")
            } else {
                l.to_string()
            }
        })
        .collect();
    while lines.last().is_some_and(|l| l.is_empty()) {
        lines.pop();
    }
    lines.join("\n")
}

/// Runs `drape leaderboard ARGS --out TMP` and returns its page as a section.
fn generate(args: &str, n: usize) -> String {
    let out = std::env::temp_dir().join(format!("drape-board-{}-{n}", std::process::id()));
    let args: Vec<&std::ffi::OsStr> = args.split_whitespace().map(std::ffi::OsStr::new).collect();
    let page = leaderboard_page(&args, &out);
    std::fs::remove_dir_all(&out).unwrap();
    as_section(&page)
}

#[test]
fn the_boards_in_docs_leaderboard_are_generated_from_their_records() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/leaderboard.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut rebuilt = String::new();
    let mut rest = text.as_str();
    let mut blocks = 0;
    while let Some(start) = rest.find(OPEN) {
        let header_end = start
            + rest[start..]
                .find("-->")
                .expect("a board marker ends with -->")
            + 3;
        let args = rest[start + OPEN.len()..header_end - 3].trim();
        assert!(
            args.contains("--publish"),
            "a board in docs/leaderboard.md is a board of record: `{args}` needs --publish"
        );
        let body_end = header_end
            + rest[header_end..]
                .find(CLOSE)
                .unwrap_or_else(|| panic!("the board `{args}` has no {CLOSE}"));
        let published = rest[header_end..body_end].trim();
        let generated = generate(args, blocks);
        if std::env::var_os("DRAPE_BLESS_BOARD").is_none() {
            assert!(
                published == generated,
                "docs/leaderboard.md's board `drape leaderboard {args}` is not what its records make; rebuild it with `DRAPE_BLESS_BOARD=1 cargo test --workspace --test cli board`\n--- published\n{published}\n--- generated\n{generated}"
            );
        }
        rebuilt.push_str(&rest[..header_end]);
        rebuilt.push_str("\n\n");
        rebuilt.push_str(&generated);
        rebuilt.push_str("\n\n");
        rest = &rest[body_end..];
        blocks += 1;
    }
    rebuilt.push_str(rest);
    assert!(
        blocks > 0,
        "docs/leaderboard.md has no `{OPEN}...-->` board"
    );
    if std::env::var_os("DRAPE_BLESS_BOARD").is_some() {
        std::fs::write(&path, rebuilt).unwrap();
    }
}
