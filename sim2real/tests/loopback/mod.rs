//! Two ROS links on one machine, as the loopback tests make them.

use drape_sim2real::ros::{LinkOptions, RosLink};

/// A link named `name` on `domain_id`, its traffic on 127.0.0.1.
pub fn link(name: &str, domain_id: u16) -> RosLink {
    RosLink::new(&LinkOptions {
        domain_id,
        loopback_only: true,
        node_name: name.into(),
    })
    .unwrap()
}

/// A per-process domain (10–209), so parallel test runs do not hear each other; a test adds a
/// small offset of its own (the largest domain is 232).
pub fn domain() -> u16 {
    (std::process::id() % 200) as u16 + 10
}
