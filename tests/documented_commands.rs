//! Every `drape …` command line quoted in README.md and docs/ (in code blocks and in inline
//! code) parses with the CLI's own argument parser, so no quoted command can go stale.

use std::path::{Path, PathBuf};

use clap::Parser;
use clap::error::ErrorKind;
use drape::cli::Cli;

fn markdown_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = vec![root.join("README.md")];
    let mut stack = vec![root.join("docs")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// Shell words of one command line: quotes group, `#` starts a comment, and a pipe, `&&`, `;`
/// or a redirection ends the command.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut in_word = false;
    let mut quote: Option<char> = None;
    for c in line.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                in_word = true;
            }
            (None, c) if c.is_whitespace() => {
                if in_word {
                    out.push(std::mem::take(&mut word));
                    in_word = false;
                }
            }
            (None, '#') if !in_word => break,
            (None, '|' | ';' | '>' | '<' | '&') if !in_word => break,
            (None, c) => {
                word.push(c);
                in_word = true;
            }
        }
    }
    if in_word {
        out.push(word);
    }
    out
}

/// `line` with its shell variables (`${NAME}`) filled in as the shell would, with sample values:
/// 8 for a count (`…_COUNT`), 0 for anything else (an index).
fn expand(line: &str) -> String {
    let mut out = String::new();
    let mut rest = line;
    while let Some(start) = rest.find("${") {
        out.push_str(&rest[..start]);
        let Some(end) = rest[start..].find('}') else {
            break;
        };
        let name = &rest[start + 2..start + end];
        out.push_str(if name.ends_with("COUNT") { "8" } else { "0" });
        rest = &rest[start + end + 1..];
    }
    out.push_str(rest);
    out
}

/// The arguments after `drape` if `line` runs it (possibly as `target/release/drape`, after
/// `VAR=value` assignments).
fn drape_args(line: &str) -> Option<Vec<String>> {
    let w = words(&expand(line.trim().trim_start_matches("$ ")));
    let start = w
        .iter()
        .position(|x| !x.contains('=') || x.starts_with('-'))?;
    let program = &w[start];
    (program == "drape" || program.ends_with("/drape")).then(|| w[start + 1..].to_vec())
}

/// A quoted command line.
struct Quoted {
    /// Line number in the file (1-based).
    line: usize,
    /// The command.
    text: String,
    /// Inline code in prose (it may name a command without its required arguments, as in
    /// "`drape bench` writes …"); a code block line must be complete.
    inline: bool,
}

/// Every quoted command line of one Markdown text, with its line number: the lines of fenced
/// code blocks (`\` continues a line) and the inline code spans of the prose (which may wrap
/// across source lines).
fn quoted_commands(text: &str) -> Vec<Quoted> {
    let mut found = Vec::new();
    let mut prose = String::new();
    let mut in_block = false;
    let mut pending: Option<(usize, String)> = None;
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
        } else if in_block {
            let (n, joined) = match pending.take() {
                Some((n, head)) => (n, format!("{head} {}", line.trim())),
                None => (i + 1, line.to_string()),
            };
            match joined.strip_suffix('\\') {
                Some(head) => pending = Some((n, head.to_string())),
                None => found.push(Quoted {
                    line: n,
                    text: joined,
                    inline: false,
                }),
            }
        } else {
            prose.push_str(line);
        }
        prose.push('\n');
    }
    let mut offset = 0;
    for (k, span) in prose.split('`').enumerate() {
        if k % 2 == 1 && span.starts_with("drape ") {
            let line = 1 + prose[..offset].matches('\n').count();
            found.push(Quoted {
                line,
                text: span.replace('\n', " "),
                inline: true,
            });
        }
        offset += span.len() + 1;
    }
    found
}

#[test]
fn every_quoted_drape_command_parses() {
    let mut checked = 0;
    let mut failures = Vec::new();
    for file in markdown_files() {
        let text = std::fs::read_to_string(&file).unwrap();
        for q in quoted_commands(&text) {
            let Some(args) = drape_args(&q.text) else {
                continue;
            };
            checked += 1;
            let argv = std::iter::once("drape".to_string()).chain(args);
            if let Err(e) = Cli::try_parse_from(argv) {
                let fine = match e.kind() {
                    ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => true,
                    ErrorKind::MissingRequiredArgument
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
                    | ErrorKind::MissingSubcommand => q.inline,
                    _ => false,
                };
                if !fine {
                    let why = e.to_string();
                    let why = why.lines().next().unwrap_or_default().to_string();
                    failures.push(format!(
                        "{}:{}: `{}`: {why}",
                        file.display(),
                        q.line,
                        q.text.trim()
                    ));
                }
            }
        }
    }
    assert!(
        checked >= 30,
        "only {checked} quoted commands found: the scan is broken"
    );
    assert!(
        failures.is_empty(),
        "{} stale commands:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_scan_finds_block_inline_and_wrapped_commands_and_rejects_a_stale_one() {
    let text = "x\n```sh\ndrape envs   # ids\nDRAPE_X=1 target/release/drape bench \\\n  --suite quick\n```\nsee `drape rollout --env\ndrape/FlattenRope-v0` or `cargo test`.\n";
    let quoted = quoted_commands(text);
    let lines: Vec<(usize, bool)> = quoted.iter().map(|q| (q.line, q.inline)).collect();
    assert_eq!(lines, vec![(3, false), (4, false), (7, true)]);
    let commands: Vec<Vec<String>> = quoted.iter().filter_map(|q| drape_args(&q.text)).collect();
    assert_eq!(
        commands,
        vec![
            vec!["envs".to_string()],
            vec!["bench".into(), "--suite".into(), "quick".into()],
            vec![
                "rollout".into(),
                "--env".into(),
                "drape/FlattenRope-v0".into()
            ],
        ]
    );
    assert_eq!(
        drape_args("drape bench --shard ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"),
        Some(vec!["bench".to_string(), "--shard".into(), "0/8".into()])
    );
    let stale = ["drape", "rollout", "--no-such-flag"];
    assert!(Cli::try_parse_from(stale).is_err());
}

#[test]
fn the_readme_env_table_is_the_registry() {
    // one row per task: its name, the ids a user is shown (the current one, then the thesis's
    // -v0 reference where there is a newer one) and the horizon
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let rows: Vec<(String, Vec<String>, usize)> = readme
        .lines()
        .filter(|l| {
            l.starts_with("| ") && l.split('|').nth(2).is_some_and(|c| c.contains("`drape/"))
        })
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let ids = cells[2]
                .split('`')
                .filter(|w| w.starts_with("drape/"))
                .map(str::to_string)
                .collect();
            let horizon = cells[3]
                .split('×')
                .map(|n| {
                    n.trim()
                        .parse::<usize>()
                        .unwrap_or_else(|_| panic!("horizon in {l}"))
                })
                .product();
            (cells[1].to_string(), ids, horizon)
        })
        .collect();
    let registry: Vec<(String, Vec<String>, usize)> = drape_envs::registry::tasks()
        .into_iter()
        .map(|t| {
            let ids = t.listed().iter().map(|s| s.id.clone()).collect();
            (t.name.clone(), ids, t.current().task.horizon)
        })
        .collect();
    assert_eq!(
        rows, registry,
        "README.md's environment table must list the registry's tasks, in order, with their current and reference ids and horizons (`drape envs` prints them)"
    );
}

#[test]
fn every_relative_link_in_the_docs_points_at_a_file() {
    let mut files = markdown_files();
    files.push(Path::new(env!("CARGO_MANIFEST_DIR")).join("models/README.md"));
    let mut broken = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let dir = file.parent().unwrap();
        for (i, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(start) = rest.find("](") {
                let after = &rest[start + 2..];
                let Some(end) = after.find(')') else {
                    break;
                };
                let target = after[..end].split('#').next().unwrap_or_default();
                let external = target.contains("://") || target.starts_with("mailto:");
                if !target.is_empty() && !external && !dir.join(target).exists() {
                    broken.push(format!("{}:{}: {target}", file.display(), i + 1));
                }
                rest = &after[end..];
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}
