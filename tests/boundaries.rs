//! Dependency boundaries anyone can check with `cargo tree`: the environments carry no agents,
//! burn or OpenCV, the figures crate nothing of drape or the simulator, and the CLI without its
//! default `robot` feature carries neither OpenCV nor ROS 2. And the patched crates of
//! `[patch.crates-io]` are the copies in vendor/ that cargo actually builds.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

/// The package names in `cargo tree -e normal` for `args`.
fn tree(args: &[&str]) -> Vec<String> {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree", "-e", "normal", "--prefix", "none", "--format", "{p}",
        ])
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

fn assert_none(packages: &[String], banned: &[&str], what: &str) {
    let found: Vec<&String> = packages
        .iter()
        .filter(|p| {
            banned
                .iter()
                .any(|b| p.as_str() == *b || p.starts_with(&format!("{b}-")))
        })
        .collect();
    assert!(found.is_empty(), "{what} depends on {found:?}");
}

#[test]
fn the_environments_carry_no_agents_burn_or_opencv() {
    let envs = tree(&["-p", "drape-envs"]);
    assert!(envs.iter().any(|p| p == "mujoco-rs"), "{envs:?}");
    assert_none(
        &envs,
        &["drape-agents", "burn", "opencv", "ros2-client"],
        "drape-envs",
    );
}

#[test]
fn the_figures_are_a_leaf_without_burn_or_mujoco() {
    let figures = tree(&["-p", "drape-figures"]);
    assert!(figures.iter().any(|p| p == "plotters"), "{figures:?}");
    assert_none(
        &figures,
        &["drape-envs", "drape-agents", "burn", "mujoco-rs", "opencv"],
        "drape-figures",
    );
}

#[test]
fn the_cli_without_robot_carries_no_opencv_or_ros() {
    let cli = tree(&["-p", "drape", "--no-default-features"]);
    assert!(cli.iter().any(|p| p == "drape-agents"), "{cli:?}");
    assert_none(
        &cli,
        &["opencv", "ros2-client", "rustdds", "drape-sim2real"],
        "drape --no-default-features",
    );
    let full = tree(&["-p", "drape"]);
    assert!(
        full.iter().any(|p| p == "opencv"),
        "the default build has the robot crate"
    );
}

/// Every crate that `[patch.crates-io]` names resolves to its copy in vendor/ and nowhere else.
/// A patch whose version no longer matches what the build asks for is dropped by cargo with only
/// a "patch was not used" warning, and every test of the patched behaviour would then pass on
/// the unpatched crate.
#[test]
fn every_patched_crate_is_built_from_vendor() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let manifest: toml::Table = std::fs::read_to_string(root.join("Cargo.toml"))
        .unwrap()
        .parse()
        .unwrap();
    let patched: Vec<&String> = manifest["patch"]["crates-io"]
        .as_table()
        .expect("Cargo.toml has [patch.crates-io]")
        .keys()
        .collect();
    assert!(!patched.is_empty());
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--all-features"])
        .current_dir(root)
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let metadata: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let vendor = root.join("vendor");
    for name in patched {
        let copies: Vec<&str> = metadata["packages"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|p| p["name"] == name.as_str())
            .map(|p| p["manifest_path"].as_str().unwrap())
            .collect();
        assert!(
            !copies.is_empty()
                && copies
                    .iter()
                    .all(|m| m.starts_with(vendor.to_str().unwrap())),
            "{name} resolves to {copies:?}, not to its patched copy in {}: pin it to the vendored \
             version (`=x.y.z` in the crate that depends on it) or update vendor/ (vendor/README.md)",
            vendor.display()
        );
    }
}

/// Module name → the modules it uses → the first place (file:line) it does.
type ModuleUses = BTreeMap<String, BTreeMap<String, String>>;

/// The top-level modules of one crate's `src/` and, for each, the modules it uses with the
/// first place it does: `use crate::a::…`, `use crate::{a, b::…}` and path-qualified
/// `crate::a::f(…)` alike. Comments and the trailing `#[cfg(test)]` module are left out.
fn module_uses(src: &Path) -> ModuleUses {
    let known = |name: &str| src.join(name).is_dir() || src.join(format!("{name}.rs")).is_file();
    let mut uses = ModuleUses::new();
    let mut files = vec![src.to_path_buf()];
    while let Some(path) = files.pop() {
        if path.is_dir() {
            files.extend(std::fs::read_dir(&path).unwrap().map(|e| e.unwrap().path()));
            continue;
        }
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let first = path.strip_prefix(src).unwrap().components().next().unwrap();
        let module = first.as_os_str().to_str().unwrap().trim_end_matches(".rs");
        if module == "lib" || module == "main" {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            if line.starts_with("#[cfg(test)]") {
                break;
            }
            if line.trim_start().starts_with("//") {
                continue;
            }
            let mut rest = line;
            while let Some(at) = rest.find("crate::") {
                rest = &rest[at + "crate::".len()..];
                for name in first_names(rest) {
                    if name != module && known(&name) {
                        let shown = path.strip_prefix(src.parent().unwrap()).unwrap();
                        let place = format!("{}:{}", shown.display(), n + 1);
                        let used = uses.entry(module.to_string()).or_default();
                        used.entry(name).or_insert(place);
                    }
                }
            }
        }
    }
    uses
}

/// The module names a path after `crate::` starts with: one (`a::…`), or the first name of
/// each item of a group (`{a, b::c}`).
fn first_names(path: &str) -> Vec<String> {
    let is_name = |c: char| c.is_alphanumeric() || c == '_';
    let Some(group) = path.strip_prefix('{') else {
        return vec![path.chars().take_while(|c| is_name(*c)).collect()];
    };
    let (mut names, mut depth, mut taking) = (vec![String::new()], 0, true);
    for c in group.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                names.push(String::new());
                taking = true;
            }
            c if depth == 0 && taking && is_name(c) => names.last_mut().unwrap().push(c),
            c if depth == 0 && !c.is_whitespace() => taking = false,
            _ => {}
        }
    }
    names
}

/// The shortest path of uses from `from` back to `from`, if any.
fn shortest_circle(uses: &ModuleUses, from: &str) -> Option<Vec<String>> {
    let mut parent: BTreeMap<String, String> = BTreeMap::new();
    let mut queue = std::collections::VecDeque::from([from.to_string()]);
    while let Some(at) = queue.pop_front() {
        for next in uses.get(&at).into_iter().flat_map(|m| m.keys()) {
            if next == from {
                let mut path = vec![at.clone()];
                while let Some(p) = parent.get(path.last().unwrap()) {
                    path.push(p.clone());
                }
                path.reverse();
                return Some(path);
            }
            if !parent.contains_key(next) && next != from {
                parent.insert(next.clone(), at.clone());
                queue.push_back(next.clone());
            }
        }
    }
    None
}

/// No crate's top-level modules use each other in a circle: the house reads bottom-up, and a
/// circle (even one closed by a single path-qualified call) makes two modules one.
#[test]
fn no_crate_has_an_import_circle() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let crates = [
        "src",
        "envs/src",
        "oracle/src",
        "figures/src",
        "agents/src",
        "benchmarks/src",
        "sim2real/src",
        "python/src",
    ];
    let mut circles = Vec::new();
    for dir in crates {
        let uses = module_uses(&root.join(dir));
        assert!(
            !uses.is_empty() || dir == "figures/src" || dir == "python/src",
            "{dir}: no module uses another, so the scan is broken"
        );
        let mut seen = std::collections::BTreeSet::new();
        for module in uses.keys() {
            let Some(circle) = shortest_circle(&uses, module) else {
                continue;
            };
            if !circle.iter().any(|m| seen.contains(m)) {
                let hops: Vec<String> = circle
                    .iter()
                    .zip(circle.iter().skip(1).chain([module]))
                    .map(|(a, b)| format!("{a} → {b} ({})", uses[a][b]))
                    .collect();
                circles.push(format!("{dir}: {}", hops.join(", ")));
            }
            seen.extend(circle);
        }
    }
    assert!(
        circles.is_empty(),
        "import circles between top-level modules (move what both need into a leaf module):\n  {}",
        circles.join("\n  ")
    );
}
