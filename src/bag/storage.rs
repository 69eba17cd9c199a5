//! The storage plugins a bag is written in and read from; apart from the writer so the
//! reader need not depend on it.

/// Storage plugin of a bag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Storage {
    Mcap,
    Sqlite3,
}

impl Storage {
    /// rosbag2's `storage_identifier`.
    pub fn identifier(self) -> &'static str {
        match self {
            Storage::Mcap => "mcap",
            Storage::Sqlite3 => "sqlite3",
        }
    }

    pub(super) fn extension(self) -> &'static str {
        match self {
            Storage::Mcap => "mcap",
            Storage::Sqlite3 => "db3",
        }
    }
}
