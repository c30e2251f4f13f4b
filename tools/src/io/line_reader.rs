//! Text lines read one at a time within a memory budget (docs/design.md §17.5): each line at
//! most [`MAX_LINE_BYTES`], the total read at most the budget, so a corrupt log (no newline for
//! gigabytes) or a gzip bomb ends in an error naming the limit instead of exhausting memory.
//!
//! Entry points: [`BoundedLines`], [`MAX_LINE_BYTES`].

use super::budget::{over_budget, MemoryBudget};
use octoslam::{Error, Result};
use std::io::{BufRead, Read};

/// The longest line accepted (bytes): a CARMEN laser line of 1081 readings takes ≈ 10 KB.
pub const MAX_LINE_BYTES: u64 = 1 << 20;

/// Lines of `reader`, counted against a budget.
pub struct BoundedLines<R> {
    reader: R,
    budget: MemoryBudget,
    /// Bytes read so far.
    total: u64,
    /// Lines read so far.
    number: usize,
    buf: Vec<u8>,
    what: &'static str,
}

impl<R: BufRead> BoundedLines<R> {
    /// Lines of `reader`; `what` names the input in errors (e.g. "CARMEN log").
    pub fn new(reader: R, budget: MemoryBudget, what: &'static str) -> Self {
        BoundedLines {
            reader,
            budget,
            total: 0,
            number: 0,
            buf: Vec::new(),
            what,
        }
    }

    /// The next line without its `\n` / `\r\n` and its 1-based number, `None` at the end.
    ///
    /// # Errors
    /// [`Error::Io`] on read or decompression failure; [`Error::Format`] for a line longer than
    /// [`MAX_LINE_BYTES`] or not UTF-8; [`Error::Rejected`] when the bytes read exceed the
    /// budget.
    pub fn next_line(&mut self) -> Result<Option<(usize, &str)>> {
        self.buf.clear();
        let limit = MAX_LINE_BYTES.min(self.budget.max_bytes.saturating_sub(self.total)) + 1;
        let n = (&mut self.reader)
            .take(limit)
            .read_until(b'\n', &mut self.buf)?;
        if n == 0 {
            return Ok(None);
        }
        self.number += 1;
        self.total += n as u64;
        if self.total > self.budget.max_bytes {
            let what = format!("{} (decompressed, line {})", self.what, self.number);
            return Err(over_budget(&what, self.budget.max_bytes));
        }
        if self.buf.last() != Some(&b'\n') && n as u64 > MAX_LINE_BYTES {
            return Err(Error::format(format!(
                "{} line {}: longer than {MAX_LINE_BYTES} bytes",
                self.what, self.number
            )));
        }
        let text = trim_newline(&self.buf);
        let line = std::str::from_utf8(text)
            .map_err(|_| Error::format(format!("{} line {}: not UTF-8", self.what, self.number)))?;
        Ok(Some((self.number, line)))
    }
}

fn trim_newline(buf: &[u8]) -> &[u8] {
    let buf = buf.strip_suffix(b"\n").unwrap_or(buf);
    buf.strip_suffix(b"\r").unwrap_or(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(data: &[u8], budget: u64) -> Result<Vec<String>> {
        let mut lines = BoundedLines::new(data, MemoryBudget::new(budget), "log");
        let mut out = Vec::new();
        while let Some((_, l)) = lines.next_line()? {
            out.push(l.to_string());
        }
        Ok(out)
    }

    #[test]
    fn lines_without_their_ends() {
        assert_eq!(all(b"a\r\nb\n\nc", 100).unwrap(), ["a", "b", "", "c"]);
    }

    #[test]
    fn limits_are_errors() {
        let e = all(b"0123456789\n0123456789\n", 15).unwrap_err();
        assert!(matches!(e, Error::Rejected(_)), "{e}");
        assert!(e.to_string().contains("line 2"), "{e}");
        let long = vec![b'x'; MAX_LINE_BYTES as usize + 10];
        let e = all(&long, 1 << 30).unwrap_err();
        assert!(e.to_string().contains("longer than"), "{e}");
        assert!(all(b"\xff\n", 100)
            .unwrap_err()
            .to_string()
            .contains("UTF-8"));
    }
}
