//! Splitter's shards as rigid bodies in a rapier3d room.
#![warn(missing_docs)]
