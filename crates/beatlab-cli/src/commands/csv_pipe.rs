//! A writer thread for a long CSV ([`CsvPipe`]): chunks formatted into
//! reused [`RowBlocks`] by the caller are written by the thread straight to
//! the [`AtomicFile`] (past its buffer) while the caller computes the next,
//! each piece's disk writeback started at once and the file fsynced after
//! the last one; two buffers circulate, so memory is that of two pieces.
//!
//! # Errors
//! The writer's [`std::io::Error`]s, naming the file, from
//! [`CsvPipe::finish`]; [`CsvPipe::send`] only says that the writer stopped.

use crate::export::RowBlocks;
use crate::output::AtomicFile;
use anyhow::Context as _;
use std::io::Write as _;

/// Formatted chunks on their way to the CSV: a writer thread writes each
/// (straight to the file, past its buffer) and starts its writeback
/// ([`AtomicFile::start_writeback`]) while the next chunk is computed, and
/// after the last one fsyncs the file ([`AtomicFile::sync_written`]) while
/// the caller finishes its run (a sweep: the veering and the text); two
/// buffers circulate, so memory stays that of two chunks' text.
pub struct CsvPipe<'s> {
    full: std::sync::mpsc::SyncSender<(RowBlocks, bool)>,
    empty: std::sync::mpsc::Receiver<RowBlocks>,
    writer: std::thread::ScopedJoinHandle<'s, anyhow::Result<()>>,
}

impl<'s> CsvPipe<'s> {
    /// Starts the writer of `file` in `s`.
    pub fn spawn<'e>(s: &'s std::thread::Scope<'s, 'e>, file: &'s mut AtomicFile) -> Self {
        let (full, written) = std::sync::mpsc::sync_channel::<(RowBlocks, bool)>(1);
        let (recycle, empty) = std::sync::mpsc::channel();
        for _ in 0..2 {
            let _ = recycle.send(RowBlocks::default());
        }
        let writer = s.spawn(move || -> anyhow::Result<()> {
            for (blocks, last) in written {
                let piece = (|| -> std::io::Result<()> {
                    let w = file.writer();
                    w.flush()?;
                    blocks.write_to(w.get_mut())?;
                    if last {
                        file.sync_written()
                    } else {
                        file.start_writeback()
                    }
                })();
                piece.with_context(|| format!("cannot write {}", file.path().display()))?;
                if recycle.send(blocks).is_err() {
                    break;
                }
            }
            Ok(())
        });
        Self {
            full,
            empty,
            writer,
        }
    }

    /// Formats a chunk by `fill` into a free buffer and hands it to the
    /// writer; `last`: the file's last rows.
    ///
    /// # Errors
    /// When the writer has stopped (its error comes from [`CsvPipe::finish`]).
    pub fn send(&mut self, last: bool, fill: impl FnOnce(&mut RowBlocks)) -> anyhow::Result<()> {
        let stopped = || anyhow::anyhow!("the CSV writer stopped");
        let mut blocks = self.empty.recv().map_err(|_| stopped())?;
        fill(&mut blocks);
        self.full.send((blocks, last)).map_err(|_| stopped())
    }

    /// Waits for every chunk sent to be written.
    ///
    /// # Errors
    /// The writer's.
    pub fn finish(self) -> anyhow::Result<()> {
        drop(self.full);
        match self.writer.join() {
            Ok(result) => result,
            Err(panic) => std::panic::resume_unwind(panic),
        }
    }
}
