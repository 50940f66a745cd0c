//! Episode recording as ROS 2 bags: a rosbag2 folder (`metadata.yaml` + one MCAP file) whose
//! messages are CDR-encoded with `ros2msg` schemas, so `ros2 bag info/play` and Python `rosbags`
//! read it; [`read_topic`] reads it back in Rust.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use byteorder::LittleEndian;
use serde::de::DeserializeOwned;

use crate::error::{RealError, Result};
use crate::msgs::RosMessage;

/// CDR little-endian encapsulation header.
const CDR_LE: [u8; 4] = [0, 1, 0, 0];

fn bag_err(path: &Path, what: impl std::fmt::Display) -> RealError {
    RealError::Bag(format!("{}: {what}", path.display()))
}

/// One topic being recorded.
#[derive(Debug, Clone)]
struct TopicInfo {
    name: String,
    type_name: String,
    channel: u16,
    count: u64,
}

/// Writes a rosbag2 folder with MCAP storage.
pub struct BagWriter {
    dir: PathBuf,
    file_name: String,
    writer: mcap::Writer<BufWriter<File>>,
    topics: Vec<TopicInfo>,
    first_ns: Option<u64>,
    last_ns: u64,
    sequence: u32,
}

impl std::fmt::Debug for BagWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagWriter")
            .field("dir", &self.dir)
            .field("topics", &self.topics)
            .finish_non_exhaustive()
    }
}

/// A handle to a topic of a [`BagWriter`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BagTopic(usize);

impl BagWriter {
    /// Creates the bag folder `dir` (it must not exist yet: a recording is never overwritten).
    pub fn create(dir: &Path) -> Result<Self> {
        if dir.exists() {
            return Err(bag_err(
                dir,
                "already exists; recordings are never overwritten, choose a new folder",
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| bag_err(dir, e))?;
        let base = dir
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_else(|| "bag".into());
        let file_name = format!("{base}_0.mcap");
        let path = dir.join(&file_name);
        let file = File::create(&path).map_err(|e| bag_err(&path, e))?;
        let writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library("drape")
            .compression(None)
            .create(BufWriter::new(file))
            .map_err(|e| bag_err(&path, e))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            file_name,
            writer,
            topics: Vec::new(),
            first_ns: None,
            last_ns: 0,
            sequence: 0,
        })
    }

    /// Adds a topic of message type `M`.
    pub fn topic<M: RosMessage>(&mut self, name: &str) -> Result<BagTopic> {
        let path = self.dir.join(&self.file_name);
        let schema = self
            .writer
            .add_schema(&M::full_name(), "ros2msg", M::definition().as_bytes())
            .map_err(|e| bag_err(&path, e))?;
        let channel = self
            .writer
            .add_channel(schema, name, "cdr", &BTreeMap::new())
            .map_err(|e| bag_err(&path, e))?;
        self.topics.push(TopicInfo {
            name: name.into(),
            type_name: M::full_name(),
            channel,
            count: 0,
        });
        Ok(BagTopic(self.topics.len() - 1))
    }

    /// Records `message` on `topic` at `time_ns` (nanoseconds since the epoch).
    pub fn write<M: RosMessage>(
        &mut self,
        topic: BagTopic,
        message: &M,
        time_ns: u64,
    ) -> Result<()> {
        let path = self.dir.join(&self.file_name);
        let mut data = CDR_LE.to_vec();
        data.extend(
            cdr_encoding::to_vec::<M, LittleEndian>(message)
                .map_err(|e| bag_err(&path, format!("encoding a {}: {e}", M::full_name())))?,
        );
        let info = &mut self.topics[topic.0];
        self.writer
            .write_to_known_channel(
                &mcap::records::MessageHeader {
                    channel_id: info.channel,
                    sequence: self.sequence,
                    log_time: time_ns,
                    publish_time: time_ns,
                },
                &data,
            )
            .map_err(|e| bag_err(&path, e))?;
        info.count += 1;
        self.sequence += 1;
        self.first_ns = Some(self.first_ns.map_or(time_ns, |t| t.min(time_ns)));
        self.last_ns = self.last_ns.max(time_ns);
        Ok(())
    }

    /// Finishes the MCAP file and writes `metadata.yaml`; returns the bag folder.
    pub fn finish(mut self) -> Result<PathBuf> {
        let path = self.dir.join(&self.file_name);
        self.writer.finish().map_err(|e| bag_err(&path, e))?;
        let start = self.first_ns.unwrap_or(0);
        let duration = self.last_ns.saturating_sub(start);
        let total: u64 = self.topics.iter().map(|t| t.count).sum();
        let mut yaml = String::new();
        yaml.push_str("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n");
        yaml.push_str(&format!("  duration:\n    nanoseconds: {duration}\n"));
        yaml.push_str(&format!(
            "  starting_time:\n    nanoseconds_since_epoch: {start}\n"
        ));
        yaml.push_str(&format!(
            "  message_count: {total}\n  topics_with_message_count:\n"
        ));
        for t in &self.topics {
            yaml.push_str(&format!(
                "    - topic_metadata:\n        name: {}\n        type: {}\n        serialization_format: cdr\n        offered_qos_profiles: ''\n      message_count: {}\n",
                t.name, t.type_name, t.count
            ));
        }
        yaml.push_str("  compression_format: ''\n  compression_mode: ''\n");
        yaml.push_str(&format!(
            "  relative_file_paths:\n    - {}\n",
            self.file_name
        ));
        yaml.push_str(&format!(
            "  files:\n    - path: {}\n      starting_time:\n        nanoseconds_since_epoch: {start}\n      duration:\n        nanoseconds: {duration}\n      message_count: {total}\n",
            self.file_name
        ));
        let meta = self.dir.join("metadata.yaml");
        std::fs::write(&meta, yaml).map_err(|e| bag_err(&meta, e))?;
        Ok(self.dir)
    }
}

/// The MCAP file of a bag folder (or the file itself).
fn mcap_file(bag: &Path) -> Result<PathBuf> {
    if bag.is_file() {
        return Ok(bag.to_path_buf());
    }
    let entries = std::fs::read_dir(bag).map_err(|e| bag_err(bag, e))?;
    entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|x| x == "mcap"))
        .ok_or_else(|| bag_err(bag, "no .mcap file in the bag folder"))
}

/// Reads every message of type `M` on `topic`, in log-time order, as `(time_ns, message)`.
pub fn read_topic<M: RosMessage + DeserializeOwned>(
    bag: &Path,
    topic: &str,
) -> Result<Vec<(u64, M)>> {
    let path = mcap_file(bag)?;
    let bytes = std::fs::read(&path).map_err(|e| bag_err(&path, e))?;
    let stream = mcap::MessageStream::new(&bytes)
        .map_err(|e| bag_err(&path, format!("not an MCAP file: {e}")))?;
    let mut out = Vec::new();
    for m in stream {
        let m = m.map_err(|e| bag_err(&path, format!("damaged record: {e}")))?;
        if m.channel.topic != topic {
            continue;
        }
        let type_name = m
            .channel
            .schema
            .as_ref()
            .map(|s| s.name.clone())
            .unwrap_or_default();
        if type_name != M::full_name() {
            return Err(bag_err(
                &path,
                format!("{topic} holds {type_name}, not {}", M::full_name()),
            ));
        }
        if m.data.len() < 4 || m.data[..4] != CDR_LE {
            return Err(bag_err(
                &path,
                format!("a message on {topic} is not little-endian CDR"),
            ));
        }
        let (msg, _) = cdr_encoding::from_bytes::<M, LittleEndian>(&m.data[4..])
            .map_err(|e| bag_err(&path, format!("decoding a {type_name} on {topic}: {e}")))?;
        out.push((m.log_time, msg));
    }
    out.sort_by_key(|(t, _)| *t);
    Ok(out)
}
