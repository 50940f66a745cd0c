//! The topic contract ([`drape_sim2real::contract`]) is what both ends create — `RealEnv` and
//! the simulated cell (camera and robot in one) — with every message type, direction and QoS,
//! nothing more; and `docs/sim2real.md`'s table says the same.

use std::sync::atomic::AtomicBool;
use std::time::Duration;

use drape_envs::scenes::SceneKind;
use drape_sim2real::config::RealConfig;
use drape_sim2real::contract::{CONTRACT, Side};
use drape_sim2real::perception::Segmentation;
use drape_sim2real::real_env::{RealEnv, RealEnvOptions};
use drape_sim2real::ros::{Endpoint, LinkOptions, Role};
use drape_sim2real::sim_robot::{SimRobot, SimRobotOptions};

const CONFIG: &str = include_str!("../config/sim.toml");
const DOCS: &str = include_str!("../../docs/sim2real.md");

fn link(name: &str) -> LinkOptions {
    LinkOptions {
        domain_id: (std::process::id() % 200) as u16 + 15,
        loopback_only: true,
        node_name: name.into(),
    }
}

/// Checks that `endpoints` are exactly the contract's for the sides in `mine`.
fn check(endpoints: &[Endpoint], config: &RealConfig, mine: &[Side], who: &str) {
    let mut expected = Vec::new();
    for c in CONTRACT {
        let Some(topic) = c.topic(&config.topics) else {
            assert!(!c.required, "{} is required", c.key);
            continue;
        };
        for (side, role) in [
            (c.publisher, Role::Publisher),
            (c.subscriber, Role::Subscriber),
        ] {
            if mine.contains(&side) {
                expected.push(Endpoint {
                    topic: topic.into(),
                    type_name: c.type_name(),
                    role,
                    qos: c.qos,
                });
            }
        }
    }
    for e in &expected {
        assert!(
            endpoints.contains(e),
            "{who} lacks {e:?}; it has {endpoints:?}"
        );
    }
    for e in endpoints {
        assert!(
            expected.contains(e),
            "{who} has {e:?}, which the contract does not name"
        );
    }
}

#[test]
fn both_ends_create_exactly_the_contracts_endpoints() {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    assert!(
        config.topics.scene_reset.is_some(),
        "the simulated cell resets scenes"
    );
    let env = RealEnv::new(
        config.clone(),
        RealEnvOptions {
            link: link("contract_env"),
            scene: SceneKind::Cloth,
            bag_dir: std::env::temp_dir().join("drape-contract-unused"),
            goal: None,
            segmentation: Segmentation::default(),
            stop: None,
            refuse_unsafe: false,
        },
    )
    .unwrap();
    check(env.endpoints(), &config, &[Side::Env], "RealEnv");
    let robot = SimRobot::new(
        &config,
        SimRobotOptions {
            env_id: "drape/SmoothCloth-v0".into(),
            seed: 0,
            domain_randomization: false,
            width: 640,
            height: 480,
            frame_period: Duration::from_millis(500),
            run_for: Duration::from_millis(200),
            link: link("contract_cell"),
        },
    )
    .unwrap();
    let report = robot.serve(&AtomicBool::new(false)).unwrap();
    check(
        &report.endpoints,
        &config,
        &[Side::Camera, Side::Robot],
        "the simulated cell",
    );
}

#[test]
fn the_documented_table_is_the_contract() {
    let section = &DOCS[DOCS.find("## Topic contract").expect("the section")..];
    let section = &section[..section[3..].find("\n#").map_or(section.len(), |i| i + 3)];
    let rows: Vec<&str> = section
        .lines()
        .filter(|l| l.starts_with("| `topics."))
        .collect();
    assert_eq!(rows.len(), CONTRACT.len(), "one row per topic: {rows:#?}");
    for c in CONTRACT {
        let row = rows
            .iter()
            .find(|r| r.starts_with(&format!("| `topics.{}` |", c.key)))
            .unwrap_or_else(|| panic!("no row for topics.{}", c.key));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        // `pkg/msg/Type` is written `pkg/Type`, as ROS users write it
        let ty = c.type_name().replace("/msg/", "/");
        assert!(cells[2].contains(&format!("`{ty}`")), "{row}: type {ty}");
        let direction = format!("{} → {}", c.publisher.name(), c.subscriber.name());
        assert_eq!(cells[3], direction, "{row}");
        assert_eq!(cells[4], c.qos.describe(), "{row}");
    }
}
