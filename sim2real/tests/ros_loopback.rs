//! ROS 2 over loopback DDS: messages cross between two nodes; a missing publisher is a timeout
//! that names the topic, never a hang.

use std::time::{Duration, Instant};

use drape_sim2real::RealError;
use drape_sim2real::msgs::{Header, Image, PoseStamped, Time};
use drape_sim2real::ros::{LinkOptions, RosLink, publish, stream_qos, wait_next};

fn link(name: &str, domain_id: u16) -> RosLink {
    RosLink::new(&LinkOptions {
        domain_id,
        loopback_only: true,
        node_name: name.into(),
    })
    .unwrap()
}

/// A per-process domain, so parallel test runs do not hear each other.
fn domain() -> u16 {
    (std::process::id() % 200) as u16 + 10
}

#[test]
fn an_image_crosses_between_two_nodes() {
    let d = domain();
    let mut camera = link("test_camera", d);
    let mut agent = link("test_agent", d);
    let topic = "/camera/color/image_raw";
    let publisher = camera.publisher::<Image>(topic, stream_qos(2)).unwrap();
    let subscription = agent.subscription::<Image>(topic, stream_qos(2)).unwrap();
    let image = Image {
        header: Header {
            stamp: Time::from_secs_f64(12.5),
            frame_id: "camera".into(),
        },
        height: 4,
        width: 3,
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: 9,
        data: (0..36).collect(),
    };
    // discovery takes a moment: publish until the message arrives, at most 15 s
    let start = Instant::now();
    let got = loop {
        publish(&publisher, topic, image.clone()).unwrap();
        match wait_next(&subscription, topic, "an image", Duration::from_millis(200)) {
            Ok(m) => break m,
            Err(RealError::Timeout { .. }) if start.elapsed() < Duration::from_secs(15) => {}
            Err(e) => panic!("{e}"),
        }
    };
    assert_eq!(got, image);
}

#[test]
fn a_missing_publisher_is_a_timeout_naming_the_topic() {
    let mut agent = link("test_lonely", domain() + 1);
    let sub = agent
        .subscription::<PoseStamped>("/nobody/here", stream_qos(1))
        .unwrap();
    let start = Instant::now();
    let err = wait_next(&sub, "/nobody/here", "a pose", Duration::from_millis(300)).unwrap_err();
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "the wait is bounded"
    );
    let text = err.to_string();
    assert!(
        text.contains("/nobody/here") && text.contains("0.3 s"),
        "{text}"
    );
}

#[test]
fn bad_topic_and_node_names_are_config_errors() {
    let e = RosLink::new(&LinkOptions {
        domain_id: domain() + 2,
        loopback_only: true,
        node_name: "bad-name".into(),
    })
    .unwrap_err();
    assert!(e.to_string().contains("bad-name"), "{e}");
    let mut l = link("test_names", domain() + 2);
    let Err(e) = l.subscription::<Image>("/camera/colour image", stream_qos(1)) else {
        panic!("a topic name with a space was accepted");
    };
    assert!(e.to_string().contains("colour image"), "{e}");
}
