//! Parts of one dataset for collection across machines: part `i/n` holds the shards whose
//! index is `i` modulo `n`. Every shard has its own seed, so the parts of a dataset collected on
//! `n` machines hold exactly the files a one-machine run writes; [`merge`](super::merge())
//! joins them into one folder.

use std::fmt;

use serde::{Deserialize, Serialize};

/// Part `index` of `count` (0-based), written `index/count`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Part {
    /// Which part, `0..count`.
    pub index: usize,
    /// How many parts.
    pub count: usize,
}

impl Part {
    /// The whole dataset (`0/1`).
    pub const WHOLE: Part = Part { index: 0, count: 1 };

    /// Whether shard `shard` belongs to this part.
    pub fn contains(self, shard: usize) -> bool {
        shard % self.count == self.index
    }

    /// Whether this is the whole dataset.
    pub fn is_whole(self) -> bool {
        self.count == 1
    }
}

impl fmt::Display for Part {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl std::str::FromStr for Part {
    type Err = String;

    /// Parses `i/n` with `i < n`, e.g. `0/4` (a Slurm array's `$SLURM_ARRAY_TASK_ID/4`).
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("--part '{s}': write it as i/n with 0 <= i < n, e.g. 0/4");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Part { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_split_the_shards_without_overlap() {
        let parts: Vec<Part> = ["0/3", "1/3", "2/3"]
            .iter()
            .map(|s| s.parse().unwrap())
            .collect();
        for shard in 0..10 {
            assert_eq!(parts.iter().filter(|p| p.contains(shard)).count(), 1);
        }
        assert!(Part::WHOLE.contains(7) && Part::WHOLE.is_whole());
        for bad in ["3/3", "1", "a/2", "0/0"] {
            let e = bad.parse::<Part>().unwrap_err();
            assert!(e.contains("i/n"), "{e}");
        }
    }
}
