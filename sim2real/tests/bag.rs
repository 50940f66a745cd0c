//! ROS 2 bags: what drape writes, drape and Python `rosbags` read back identically.

use std::path::PathBuf;
use std::process::Command;

use drape_sim2real::bag::{BagWriter, read_topic};
use drape_sim2real::msgs::{
    CameraInfo, GripperCommand, Header, Image, Point, Pose, PoseStamped, Quaternion, Time,
};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("drape-bag-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn image(k: u32) -> Image {
    Image {
        header: Header {
            stamp: Time {
                sec: 100 + k as i32,
                nanosec: 5,
            },
            frame_id: "camera_color".into(),
        },
        height: 2,
        width: 3,
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: 9,
        data: (0..18).map(|i| (i * 7 + k) as u8).collect(),
    }
}

fn pose(k: u32) -> PoseStamped {
    PoseStamped {
        header: Header {
            stamp: Time {
                sec: 100 + k as i32,
                nanosec: 0,
            },
            frame_id: "panda_link0".into(),
        },
        pose: Pose {
            position: Point {
                x: 0.4 + f64::from(k) * 0.01,
                y: -0.1,
                z: 0.2,
            },
            orientation: Quaternion {
                x: 1.0,
                y: 0.0,
                z: 0.0,
                w: 0.0,
            },
        },
    }
}

fn write_bag(dir: &std::path::Path) {
    let mut bag = BagWriter::create(dir).unwrap();
    let color = bag.topic::<Image>("/camera/color/image_raw").unwrap();
    let target = bag.topic::<PoseStamped>("/drape/ee_target").unwrap();
    let info = bag
        .topic::<CameraInfo>("/camera/color/camera_info")
        .unwrap();
    let grip = bag.topic::<GripperCommand>("/drape/gripper").unwrap();
    let ci = CameraInfo {
        height: 720,
        width: 1280,
        distortion_model: "plumb_bob".into(),
        d: vec![0.1, -0.05, 0.0, 0.0, 0.01],
        k: [607.0, 0.0, 639.5, 0.0, 607.0, 359.5, 0.0, 0.0, 1.0],
        ..CameraInfo::default()
    };
    bag.write(info, &ci, 99_000_000_000).unwrap();
    for k in 0..3 {
        let t = (100 + u64::from(k)) * 1_000_000_000;
        bag.write(color, &image(k), t).unwrap();
        bag.write(target, &pose(k), t + 1).unwrap();
    }
    bag.write(
        grip,
        &GripperCommand {
            position: 0.0,
            max_effort: 20.0,
        },
        102_500_000_000,
    )
    .unwrap();
    bag.finish().unwrap();
}

#[test]
fn drape_reads_back_what_it_wrote() {
    let dir = tmp("rust");
    write_bag(&dir);
    assert!(dir.join("metadata.yaml").exists());
    let images = read_topic::<Image>(&dir, "/camera/color/image_raw").unwrap();
    assert_eq!(images.len(), 3);
    for (k, (t, m)) in images.iter().enumerate() {
        assert_eq!(*t, (100 + k as u64) * 1_000_000_000);
        assert_eq!(*m, image(k as u32));
    }
    let poses = read_topic::<PoseStamped>(&dir, "/drape/ee_target").unwrap();
    assert_eq!(
        poses.iter().map(|p| p.1.clone()).collect::<Vec<_>>(),
        (0..3).map(pose).collect::<Vec<_>>()
    );
    // the wrong type for a topic is an error, not garbage
    let e = read_topic::<PoseStamped>(&dir, "/camera/color/image_raw")
        .unwrap_err()
        .to_string();
    assert!(e.contains("sensor_msgs/msg/Image"), "{e}");
    // a recording is never overwritten
    let e = BagWriter::create(&dir).unwrap_err().to_string();
    assert!(e.contains("already exists"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn python_rosbags_reads_the_bag() {
    let dir = tmp("python");
    write_bag(&dir);
    let python = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python");
    assert!(
        python.exists(),
        "no project venv at {}: run `bash scripts/setup.sh`",
        python.display()
    );
    let script = r#"
import sys, json
from pathlib import Path
from rosbags.highlevel import AnyReader
out = {}
with AnyReader([Path(sys.argv[1])]) as reader:
    for conn, t, raw in reader.messages():
        m = reader.deserialize(raw, conn.msgtype)
        if conn.msgtype == 'sensor_msgs/msg/Image':
            out.setdefault('images', []).append([t, m.header.stamp.sec, m.header.frame_id, m.width, m.height, m.encoding, list(bytes(m.data))])
        elif conn.msgtype == 'geometry_msgs/msg/PoseStamped':
            out.setdefault('poses', []).append([t, m.pose.position.x, m.header.frame_id, m.pose.orientation.x])
        elif conn.msgtype == 'sensor_msgs/msg/CameraInfo':
            out['info'] = [m.width, m.distortion_model, list(m.d), list(m.k)]
        elif conn.msgtype == 'control_msgs/msg/GripperCommand':
            out['gripper'] = [t, m.position, m.max_effort]
print(json.dumps(out))
"#;
    let out = Command::new(&python)
        .arg("-c")
        .arg(script)
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "rosbags failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let images = v["images"].as_array().unwrap();
    assert_eq!(images.len(), 3);
    for (k, im) in images.iter().enumerate() {
        let want = image(k as u32);
        assert_eq!(im[0], (100 + k as u64) * 1_000_000_000);
        assert_eq!(im[1], want.header.stamp.sec);
        assert_eq!(im[2], "camera_color");
        assert_eq!((im[3].as_u64(), im[4].as_u64()), (Some(3), Some(2)));
        assert_eq!(im[5], "rgb8");
        let data: Vec<u8> = im[6]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as u8)
            .collect();
        assert_eq!(data, want.data);
    }
    assert_eq!(v["poses"][2][1].as_f64().unwrap(), pose(2).pose.position.x);
    assert_eq!(v["info"][1], "plumb_bob");
    assert_eq!(v["info"][3][2].as_f64().unwrap(), 639.5);
    assert_eq!(v["gripper"][2].as_f64().unwrap(), 20.0);
    std::fs::remove_dir_all(&dir).unwrap();
}
