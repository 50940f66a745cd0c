//! Full-size camera frames over loopback DDS while every core is busy. The cell's colour
//! (640×480 `rgb8`, 900 KiB) and depth (`16UC1`, 600 KiB) frames travel as RTPS fragments packed
//! into loopback datagrams of up to 64 KiB; a participant whose event loop is starved of CPU
//! drops datagrams once its socket's receive buffer fills, and a reliable stream whose repair
//! stalled would deliver nothing after that. The test streams pairs at ten times the cell's idle
//! frame rate between two links, on an idle process, then beside twice as many spinning threads
//! as cores, then idle again, and requires complete pairs to keep arriving throughout.

use std::collections::BTreeSet;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use drape_sim2real::contract;
use drape_sim2real::msgs::{Header, Image, Time};
use drape_sim2real::ros::{RosLink, drain, publish};

mod loopback;
use loopback::{domain, link};

const WIDTH: u32 = 640;
const HEIGHT: u32 = 480;
/// A pair every 50 ms: ten times the simulated cell's idle rate.
const PERIOD: Duration = Duration::from_millis(50);
/// How long each phase streams.
const PHASE: Duration = Duration::from_secs(6);
/// The longest a stream under load may go without a complete pair: the env's image timeout is
/// 10 s, and the cell publishes a pair every 0.5 s when idle.
const LONGEST_GAP: Duration = Duration::from_secs(2);

fn frame(stamp: Time, encoding: &str, bytes_per_pixel: u32, fill: u8) -> Image {
    Image {
        header: Header {
            stamp,
            frame_id: "camera".into(),
        },
        height: HEIGHT,
        width: WIDTH,
        encoding: encoding.into(),
        is_bigendian: 0,
        step: WIDTH * bytes_per_pixel,
        data: vec![fill; (WIDTH * HEIGHT * bytes_per_pixel) as usize],
    }
}

/// Threads that spin until dropped.
struct Busy {
    stop: Arc<AtomicBool>,
    threads: Vec<JoinHandle<u64>>,
}

impl Busy {
    fn start(n: usize) -> Self {
        let stop = Arc::new(AtomicBool::new(false));
        let threads = (0..n)
            .map(|_| {
                let stop = stop.clone();
                std::thread::spawn(move || {
                    let mut x = 0u64;
                    while !stop.load(Ordering::Relaxed) {
                        x = std::hint::black_box(
                            x.wrapping_mul(6364136223846793005).wrapping_add(1),
                        );
                    }
                    x
                })
            })
            .collect();
        Self { stop, threads }
    }
}

impl Drop for Busy {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// The kernel's count of UDP datagrams dropped for a full receive buffer (Linux), machine-wide.
fn udp_receive_buffer_errors() -> Option<u64> {
    let snmp = std::fs::read_to_string("/proc/net/snmp").ok()?;
    let mut udp = snmp.lines().filter(|l| l.starts_with("Udp:"));
    let (names, values) = (udp.next()?, udp.next()?);
    let at = names.split_whitespace().position(|n| n == "RcvbufErrors")?;
    values.split_whitespace().nth(at)?.parse().ok()
}

/// What one phase of streaming delivered.
#[derive(Debug)]
struct Delivery {
    sent: usize,
    complete_pairs: usize,
    colours: usize,
    depths: usize,
    longest_gap: Duration,
    receive_buffer_drops: Option<u64>,
}

/// The camera's and the agent's ends of the two image topics.
struct Stream {
    color_out: ros2_client::Publisher<Image>,
    depth_out: ros2_client::Publisher<Image>,
    color_in: ros2_client::Subscription<Image>,
    depth_in: ros2_client::Subscription<Image>,
    _links: (RosLink, RosLink),
    next_stamp: f64,
}

impl Stream {
    fn open(domain_id: u16, tag: &str) -> Self {
        let mut camera = link(&format!("load_camera_{tag}"), domain_id);
        let mut agent = link(&format!("load_agent_{tag}"), domain_id);
        let (color, depth) = ("/camera/color/image_raw", "/camera/depth/image_raw");
        Self {
            color_out: camera.publisher(color, contract::COLOR.qos).unwrap(),
            depth_out: camera.publisher(depth, contract::DEPTH.qos).unwrap(),
            color_in: agent.subscription(color, contract::COLOR.qos).unwrap(),
            depth_in: agent.subscription(depth, contract::DEPTH.qos).unwrap(),
            _links: (camera, agent),
            next_stamp: 1.0,
        }
    }

    fn publish_pair(&mut self) -> Time {
        let stamp = Time::from_secs_f64(self.next_stamp);
        self.next_stamp += PERIOD.as_secs_f64();
        publish(&self.color_out, "color", frame(stamp, "rgb8", 3, 7)).unwrap();
        publish(&self.depth_out, "depth", frame(stamp, "16UC1", 2, 9)).unwrap();
        stamp
    }

    /// Publishes until a pair has crossed (discovery takes a moment), at most 20 s.
    fn connect(&mut self) {
        let start = Instant::now();
        let (mut c, mut d) = (false, false);
        while !(c && d) {
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "no frames crossed between the links within 20 s"
            );
            self.publish_pair();
            std::thread::sleep(PERIOD);
            c |= !drain(&self.color_in, "color").unwrap().is_empty();
            d |= !drain(&self.depth_in, "depth").unwrap().is_empty();
        }
        std::thread::sleep(Duration::from_millis(300));
        drain(&self.color_in, "color").unwrap();
        drain(&self.depth_in, "depth").unwrap();
    }

    /// Streams for `PHASE`, polling as the env does, and counts what arrived.
    fn stream(&mut self) -> Delivery {
        let drops_before = udp_receive_buffer_errors();
        let (mut colours, mut depths) = (BTreeSet::<Time>::new(), BTreeSet::<Time>::new());
        let (mut sent, mut complete) = (0, 0);
        let start = Instant::now();
        let (mut last_pair, mut longest_gap) = (start, Duration::ZERO);
        let mut next_send = start;
        while start.elapsed() < PHASE {
            if Instant::now() >= next_send {
                self.publish_pair();
                sent += 1;
                next_send += PERIOD;
            }
            // a pair completes when the second of its two frames arrives, whichever it is
            let before = complete;
            for m in drain(&self.color_in, "color").unwrap() {
                complete += usize::from(depths.contains(&m.header.stamp));
                colours.insert(m.header.stamp);
            }
            for m in drain(&self.depth_in, "depth").unwrap() {
                complete += usize::from(colours.contains(&m.header.stamp));
                depths.insert(m.header.stamp);
            }
            if complete > before {
                longest_gap = longest_gap.max(last_pair.elapsed());
                last_pair = Instant::now();
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        longest_gap = longest_gap.max(last_pair.elapsed());
        Delivery {
            sent,
            complete_pairs: complete,
            colours: colours.len(),
            depths: depths.len(),
            longest_gap,
            receive_buffer_drops: udp_receive_buffer_errors()
                .zip(drops_before)
                .map(|(a, b)| a - b),
        }
    }
}

fn cores() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

#[test]
fn full_size_frames_keep_arriving_while_every_core_is_busy() {
    let mut stream = Stream::open(domain() + 5, "one");
    stream.connect();
    let idle = stream.stream();
    let loaded = {
        let _busy = Busy::start(2 * cores());
        stream.stream()
    };
    let after = stream.stream();
    for (phase, d) in [("idle", &idle), ("loaded", &loaded), ("after", &after)] {
        eprintln!(
            "dds load: {phase}: {} of {} pairs complete ({} colour, {} depth frames), longest \
             gap {:.3} s, UDP receive-buffer drops {:?}",
            d.complete_pairs,
            d.sent,
            d.colours,
            d.depths,
            d.longest_gap.as_secs_f64(),
            d.receive_buffer_drops
        );
    }
    assert!(
        idle.complete_pairs * 2 >= idle.sent,
        "an idle stream delivers most pairs: {idle:?}"
    );
    for (phase, d) in [("under load", &loaded), ("after the load", &after)] {
        assert!(
            d.complete_pairs > 0 && d.longest_gap <= LONGEST_GAP,
            "{phase} the stream went {:.1} s without a complete pair (at most {:.1} s): {d:?}",
            d.longest_gap.as_secs_f64(),
            LONGEST_GAP.as_secs_f64()
        );
    }
}
