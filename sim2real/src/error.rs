//! Errors of the real-robot side.

/// What can go wrong.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RealError {
    /// The configuration file is malformed or has a bad value.
    #[error("robot configuration: {0}")]
    Config(String),
    /// A target lies outside the safety envelope; nothing was sent to the robot.
    #[error(
        "unsafe target {point:?} (metres, robot base frame): {reason}; nothing was sent to the robot"
    )]
    Unsafe {
        /// The offending point.
        point: [f64; 3],
        /// Which limit it breaks and what is allowed.
        reason: String,
    },
    /// The ROS 2 middleware failed (participant, topic, publisher or subscription creation, or
    /// a write).
    #[error("ROS 2: {0}")]
    Ros(String),
    /// A message did not arrive in time.
    #[error("no {what} on {topic} within {waited_s:.1} s: {hint}")]
    Timeout {
        /// What was awaited.
        what: String,
        /// The topic.
        topic: String,
        /// How long it waited (s).
        waited_s: f64,
        /// What to check.
        hint: String,
    },
    /// Perception (OpenCV) failed or got a malformed frame.
    #[error("perception: {0}")]
    Perception(String),
    /// Writing or reading a bag failed.
    #[error("bag {0}")]
    Bag(String),
    /// A stop was asked for (Ctrl-C) and the env refused to start another action; the arm is
    /// at rest after the last one.
    #[error(
        "stopped on request before action {step}; the arm is at rest after the last action and the episode's bag is closed"
    )]
    Interrupted {
        /// The action that was not started (0-based).
        step: usize,
    },
    /// Writing or reading a goal folder failed (see [`goal`](crate::goal)).
    #[error("goal {0}")]
    Goal(String),
    /// A replayed episode was given an action other than the recorded one, or the recording
    /// lacks what a replay needs.
    #[error("replay: {0}")]
    Replay(String),
    /// A geometric computation has no answer (a ray parallel to the table, a singular pose).
    #[error("geometry: {0}")]
    Geometry(String),
}

/// Result of the real-robot side.
pub type Result<T> = std::result::Result<T, RealError>;

impl From<RealError> for drape_envs::EnvError {
    fn from(e: RealError) -> Self {
        drape_envs::EnvError::Backend(Box::new(e))
    }
}
