//! `BagReplayEnv` refuses recordings it cannot replay, naming what is missing. (Replaying a
//! real episode is tested end to end in tests/e2e.rs.)

use std::path::PathBuf;

use drape_sim2real::bag::BagWriter;
use drape_sim2real::bag_replay::BagReplayEnv;
use drape_sim2real::config::RealConfig;
use drape_sim2real::msgs::{EpisodeEvent, Header, Image, Time};
use drape_sim2real::perception::Segmentation;
use drape_sim2real::recorder::EPISODE_TOPIC;

const CONFIG: &str = include_str!("../config/sim.toml");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("drape-replay-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn open_err(dir: &std::path::Path) -> String {
    let config = RealConfig::from_toml(CONFIG).unwrap();
    BagReplayEnv::open(dir, &config, &Segmentation::default(), None)
        .unwrap_err()
        .to_string()
}

#[test]
fn a_bag_without_episode_events_is_refused() {
    let dir = tmp("no-events");
    let mut bag = BagWriter::create(&dir).unwrap();
    let color = bag.topic::<Image>("/camera/color/image_raw").unwrap();
    bag.write(color, &Image::default(), 1).unwrap();
    bag.finish().unwrap();
    let e = open_err(&dir);
    assert!(
        e.contains("no reset event") && e.contains(EPISODE_TOPIC),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_event_whose_frames_are_missing_is_refused() {
    let dir = tmp("no-frames");
    let mut bag = BagWriter::create(&dir).unwrap();
    let events = bag.topic::<EpisodeEvent>(EPISODE_TOPIC).unwrap();
    let event = EpisodeEvent {
        header: Header {
            stamp: Time { sec: 7, nanosec: 0 },
            frame_id: String::new(),
        },
        event: "reset".into(),
        step: 0,
        action: [0.0; 6],
    };
    bag.write(events, &event, 7_000_000_000).unwrap();
    bag.finish().unwrap();
    let e = open_err(&dir);
    assert!(
        e.contains("stamped 7.000 s") && e.contains("/camera/color/image_raw"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
