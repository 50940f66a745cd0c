//! The ROS 2 link: a node on a DDS participant (pure Rust, no ROS installation), with typed
//! publishers and subscriptions and bounded waits. Every wait has a deadline; a message that
//! does not come is a [`RealError::Timeout`] naming the topic, never a hang.
//!
//! [`LinkOptions::loopback_only`] restricts the participant to 127.0.0.1 (tests, and a simulated
//! robot on the same machine).
//!
//! [`RosLink::new`] starts the participant's threads with signals blocked: RustDDS ends its
//! event loop for good when a poll is interrupted, and a process-directed signal (a Ctrl-C that
//! `drape robot run` handles, a child's SIGCHLD) may be delivered to any thread that does not
//! block it.

use std::net::{IpAddr, Ipv4Addr};
use std::time::{Duration, Instant};

use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::{
    Context, DEFAULT_PUBLISHER_QOS, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher,
    QosProfile, Subscription,
};

use crate::error::{RealError, Result};
use crate::msgs::RosMessage;

/// The largest DDS domain (ROS_DOMAIN_ID) a link takes: RTPS maps domain `d` to UDP ports from
/// 7400 + 250·d, and above 232 they pass 65535.
pub const MAX_DOMAIN_ID: u16 = 232;

/// How to join the ROS 2 graph.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkOptions {
    /// DDS domain (ROS_DOMAIN_ID).
    pub domain_id: u16,
    /// Use only the loopback interface.
    pub loopback_only: bool,
    /// Node name (letters, digits, `_`).
    pub node_name: String,
}

/// A node and the participant it lives on.
pub struct RosLink {
    node: Node,
    _context: Context,
    endpoints: Vec<Endpoint>,
}

impl std::fmt::Debug for RosLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosLink").finish_non_exhaustive()
    }
}

fn ros(e: impl std::fmt::Debug) -> RealError {
    RealError::Ros(format!("{e:?}"))
}

/// The QoS of a topic of the contract.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Qos {
    /// Reliable, volatile, the latest `depth` messages kept: frames and statuses (a reader
    /// that joins late wants the next one, not old ones).
    Stream {
        /// Messages kept.
        depth: usize,
    },
    /// Reliable, transient-local, `depth` kept: commands (a robot whose subscription matches
    /// late still gets what it missed).
    Command {
        /// Messages kept.
        depth: usize,
    },
}

impl Qos {
    /// The DDS profile.
    pub fn profile(&self) -> QosProfile {
        match *self {
            Qos::Stream { depth } => {
                DEFAULT_PUBLISHER_QOS.history(ros2_client::qos::History::KeepLast { depth })
            }
            Qos::Command { depth } => Qos::Stream { depth }
                .profile()
                .durability(ros2_client::qos::Durability::TransientLocal),
        }
    }

    /// In words, as the contract's table writes it: `reliable, keep last 2`.
    pub fn describe(&self) -> String {
        match self {
            Qos::Stream { depth } => format!("reliable, keep last {depth}"),
            Qos::Command { depth } => format!("reliable, transient-local, keep last {depth}"),
        }
    }
}

/// [`Qos::Stream`] of `depth`.
pub fn stream_qos(depth: usize) -> Qos {
    Qos::Stream { depth }
}

/// [`Qos::Command`] of `depth`.
pub fn command_qos(depth: usize) -> Qos {
    Qos::Command { depth }
}

/// Which way an endpoint carries messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// It publishes.
    Publisher,
    /// It subscribes.
    Subscriber,
}

/// A publisher or subscription a link created: what the contract test checks.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Endpoint {
    /// The topic.
    pub topic: String,
    /// The message type, `pkg/msg/Type`.
    pub type_name: String,
    /// Publisher or subscriber.
    pub role: Role,
    /// Its QoS.
    pub qos: Qos,
}

/// Splits `/a/b/c` into a ROS name (namespace `/a/b`, base `c`).
fn topic_name(topic: &str) -> Result<Name> {
    let (ns, base) = match topic.rsplit_once('/') {
        Some(("", base)) => ("/", base),
        Some((ns, base)) => (ns, base),
        None => ("/", topic),
    };
    Name::new(ns, base).map_err(|e| {
        RealError::Config(format!(
            "topic '{topic}' is not a valid ROS 2 name ({e:?}); use /segments/of_letters_digits_and_underscores"
        ))
    })
}

/// Blocks every asynchronous signal in this thread while it lives; threads started meanwhile
/// inherit the mask and keep it.
///
/// Seen with `drape robot run` on a loaded 2-core machine: glibc's `posix_spawn` (running
/// `git rev-parse`) blocks the spawning thread's signals until the child has exec'd; when the
/// child ends before that thread restores its mask, the SIGCHLD goes to a DDS thread, whose
/// `epoll_wait` fails with EINTR, and the participant is gone while the process runs on (every
/// wait then times out). The faults a thread raises itself (SIGSEGV, SIGBUS, SIGFPE, SIGILL,
/// SIGTRAP, SIGABRT) stay unblocked.
struct SignalsBlocked(libc::sigset_t);

impl SignalsBlocked {
    fn new() -> Self {
        // SAFETY: the sets are initialised by sigemptyset/sigfillset before use, and
        // pthread_sigmask only changes this thread's mask
        unsafe {
            let mut block: libc::sigset_t = std::mem::zeroed();
            libc::sigfillset(&mut block);
            for fault in [
                libc::SIGSEGV,
                libc::SIGBUS,
                libc::SIGFPE,
                libc::SIGILL,
                libc::SIGTRAP,
                libc::SIGABRT,
            ] {
                libc::sigdelset(&mut block, fault);
            }
            let mut before: libc::sigset_t = std::mem::zeroed();
            libc::sigemptyset(&mut before);
            libc::pthread_sigmask(libc::SIG_BLOCK, &block, &mut before);
            Self(before)
        }
    }
}

impl Drop for SignalsBlocked {
    fn drop(&mut self) {
        // SAFETY: restores the mask saved by `new`, in the same thread
        unsafe {
            libc::pthread_sigmask(libc::SIG_SETMASK, &self.0, std::ptr::null_mut());
        }
    }
}

impl RosLink {
    /// Creates the participant and the node; their threads take no signals. A domain above
    /// [`MAX_DOMAIN_ID`] is a [`RealError::Config`].
    pub fn new(opts: &LinkOptions) -> Result<Self> {
        if opts.domain_id > MAX_DOMAIN_ID {
            return Err(RealError::Config(format!(
                "ROS_DOMAIN_ID {} is out of range: DDS maps domains 0-{MAX_DOMAIN_ID} to UDP \
                 ports (ROS 2 recommends 0-101 on Linux); use the domain the cell uses",
                opts.domain_id
            )));
        }
        let _quiet = SignalsBlocked::new();
        let mut builder = DomainParticipantBuilder::new(opts.domain_id);
        if opts.loopback_only {
            builder = builder.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
        }
        let participant = builder.build().map_err(ros)?;
        let context = Context::from_domain_participant(participant).map_err(ros)?;
        let name = NodeName::new("/drape", &opts.node_name).map_err(|e| {
            RealError::Config(format!(
                "node name '{}' is not allowed ({e:?}); use letters, digits and _",
                opts.node_name
            ))
        })?;
        let node = context.new_node(name, NodeOptions::new()).map_err(ros)?;
        Ok(Self {
            node,
            _context: context,
            endpoints: Vec::new(),
        })
    }

    /// Every publisher and subscription created on this link, in order.
    pub fn endpoints(&self) -> &[Endpoint] {
        &self.endpoints
    }

    fn note<M: RosMessage>(&mut self, topic: &str, role: Role, qos: Qos) {
        self.endpoints.push(Endpoint {
            topic: topic.into(),
            type_name: M::full_name(),
            role,
            qos,
        });
    }

    /// The ROS topic `topic` of message type `M`.
    fn topic<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::dds::rustdds::Topic> {
        self.node
            .create_topic(
                &topic_name(topic)?,
                MessageTypeName::new(M::PACKAGE, M::TYPE),
                qos,
            )
            .map_err(ros)
    }

    /// A publisher of `M` on `topic`.
    pub fn publisher<M: RosMessage>(&mut self, topic: &str, qos: Qos) -> Result<Publisher<M>> {
        let t = self.topic::<M>(topic, &qos.profile())?;
        let p = self.node.create_publisher(&t, None).map_err(ros)?;
        self.note::<M>(topic, Role::Publisher, qos);
        Ok(p)
    }

    /// A subscription to `M` on `topic`.
    pub fn subscription<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: Qos,
    ) -> Result<Subscription<M>> {
        let t = self.topic::<M>(topic, &qos.profile())?;
        let s = self.node.create_subscription(&t, None).map_err(ros)?;
        self.note::<M>(topic, Role::Subscriber, qos);
        Ok(s)
    }
}

/// Publishes `message`, naming the topic on failure.
pub fn publish<M: RosMessage>(publisher: &Publisher<M>, topic: &str, message: M) -> Result<()> {
    publisher
        .publish(message)
        .map_err(|e| RealError::Ros(format!("publishing on {topic}: {e:?}")))
}

/// How often a wait looks for new messages.
const POLL: Duration = Duration::from_millis(2);

/// Waits at most `timeout` for the next message on `sub`.
pub fn wait_next<M: RosMessage>(
    sub: &Subscription<M>,
    topic: &str,
    what: &str,
    timeout: Duration,
) -> Result<M> {
    let start = Instant::now();
    loop {
        match sub.take() {
            Ok(Some((m, _))) => return Ok(m),
            Ok(None) => {}
            Err(e) => return Err(RealError::Ros(format!("reading {topic}: {e:?}"))),
        }
        if start.elapsed() >= timeout {
            return Err(RealError::Timeout {
                what: what.into(),
                topic: topic.into(),
                waited_s: start.elapsed().as_secs_f64(),
                hint: "is the camera/robot node running, on the same ROS_DOMAIN_ID and network?"
                    .into(),
            });
        }
        std::thread::sleep(POLL);
    }
}

/// Waits at most `timeout` for a message on `sub`, then returns the newest one that arrived
/// without waiting further (older ones are dropped).
pub fn wait_latest<M: RosMessage>(
    sub: &Subscription<M>,
    topic: &str,
    what: &str,
    timeout: Duration,
) -> Result<M> {
    let mut newest = wait_next(sub, topic, what, timeout)?;
    while let Ok(Some((m, _))) = sub.take() {
        newest = m;
    }
    Ok(newest)
}

/// Takes every message waiting on `sub` now, oldest first, without waiting.
pub fn drain<M: RosMessage>(sub: &Subscription<M>, topic: &str) -> Result<Vec<M>> {
    let mut out = Vec::new();
    loop {
        match sub.take() {
            Ok(Some((m, _))) => out.push(m),
            Ok(None) => return Ok(out),
            Err(e) => return Err(RealError::Ros(format!("reading {topic}: {e:?}"))),
        }
    }
}

/// Wall-clock time since the Unix epoch, as message stamps carry it.
pub fn now() -> crate::msgs::Time {
    let d = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default();
    crate::msgs::Time {
        sec: d.as_secs() as i32,
        nanosec: d.subsec_nanos(),
    }
}

/// Nanoseconds of a stamp, as bags record log times.
pub fn nanos(t: crate::msgs::Time) -> u64 {
    t.sec.max(0) as u64 * 1_000_000_000 + u64::from(t.nanosec)
}
