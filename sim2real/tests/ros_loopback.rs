//! ROS 2 over loopback DDS: messages cross between two nodes, also after the process has
//! taken signals; a missing publisher is a timeout that names the topic, never a hang.

use std::time::{Duration, Instant};

use drape_sim2real::RealError;
use drape_sim2real::msgs::{Header, Image, PoseStamped, Time};
use drape_sim2real::ros::{LinkOptions, MAX_DOMAIN_ID, RosLink, publish, stream_qos, wait_next};

mod loopback;
use loopback::{domain, link};

fn image(stamp: f64) -> Image {
    Image {
        header: Header {
            stamp: Time::from_secs_f64(stamp),
            frame_id: "camera".into(),
        },
        height: 4,
        width: 3,
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: 9,
        data: (0..36).collect(),
    }
}

/// Publishes `message` until it arrives on `subscription` (discovery takes a moment), at most
/// `limit`.
fn cross(
    publisher: &ros2_client::Publisher<Image>,
    subscription: &ros2_client::Subscription<Image>,
    topic: &str,
    message: &Image,
    limit: Duration,
) -> Image {
    let start = Instant::now();
    loop {
        publish(publisher, topic, message.clone()).unwrap();
        match wait_next(subscription, topic, "an image", Duration::from_millis(200)) {
            Ok(m) if m == *message => return m,
            Ok(_) => {}
            Err(RealError::Timeout { .. }) if start.elapsed() < limit => {}
            Err(e) => panic!("{e}"),
        }
    }
}

#[test]
fn an_image_crosses_between_two_nodes() {
    let d = domain();
    let mut camera = link("test_camera", d);
    let mut agent = link("test_agent", d);
    let topic = "/camera/color/image_raw";
    let publisher = camera.publisher::<Image>(topic, stream_qos(2)).unwrap();
    let subscription = agent.subscription::<Image>(topic, stream_qos(2)).unwrap();
    let sent = image(12.5);
    let got = cross(
        &publisher,
        &subscription,
        topic,
        &sent,
        Duration::from_secs(15),
    );
    assert_eq!(got, sent);
}

extern "C" fn ignore_signal(_: libc::c_int) {}

/// A signal the process handles may land on any of its threads, a DDS thread included: a
/// Ctrl-C (`drape robot run` handles it), or a child's SIGCHLD that arrives while glibc's
/// `posix_spawn` has blocked the spawning thread's signals (seen with `git rev-parse` under
/// load). A DDS event loop whose poll is interrupted ends for good, and the link goes silent.
#[test]
fn signals_on_every_thread_do_not_silence_a_link() {
    let d = domain() + 3;
    let mut camera = link("test_signal_camera", d);
    let mut agent = link("test_signal_agent", d);
    let topic = "/camera/color/image_raw";
    let publisher = camera.publisher::<Image>(topic, stream_qos(2)).unwrap();
    let subscription = agent.subscription::<Image>(topic, stream_qos(2)).unwrap();
    cross(
        &publisher,
        &subscription,
        topic,
        &image(1.0),
        Duration::from_secs(15),
    );
    // a handled signal, sent to each thread of this process in turn (the threads that block it
    // keep it pending, harmlessly)
    // SAFETY: a handler that does nothing is async-signal-safe
    let handler = ignore_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
    assert_ne!(
        unsafe { libc::signal(libc::SIGUSR1, handler) },
        libc::SIG_ERR
    );
    let me = unsafe { libc::gettid() };
    let (pid, mut hit) = (std::process::id() as libc::pid_t, 0);
    for _ in 0..3 {
        for task in std::fs::read_dir("/proc/self/task").unwrap() {
            let tid: libc::pid_t = task.unwrap().file_name().to_str().unwrap().parse().unwrap();
            if tid != me {
                // SAFETY: tgkill only sends a signal; a thread that ended is ESRCH
                let sent = unsafe { libc::syscall(libc::SYS_tgkill, pid, tid, libc::SIGUSR1) };
                hit += usize::from(sent == 0);
            }
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    assert!(hit >= 3, "the other threads were signalled ({hit} sends)");
    let after = image(2.0);
    let got = cross(
        &publisher,
        &subscription,
        topic,
        &after,
        Duration::from_secs(10),
    );
    assert_eq!(got, after, "the link still carries messages");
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

#[test]
fn a_domain_without_ports_is_refused_naming_the_range() {
    let options = |domain_id| LinkOptions {
        domain_id,
        loopback_only: true,
        node_name: "test_domain".into(),
    };
    let Err(err) = RosLink::new(&options(MAX_DOMAIN_ID + 1)) else {
        panic!("domain {} was accepted", MAX_DOMAIN_ID + 1)
    };
    let text = err.to_string();
    assert!(
        matches!(err, RealError::Config(_)) && text.contains("233") && text.contains("0-232"),
        "{text}"
    );
    assert!(RosLink::new(&options(MAX_DOMAIN_ID)).is_ok());
}
