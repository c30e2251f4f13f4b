//! A small Markdown document builder for report summaries.
//!
//! Entry point: [`Markdown`].

use octoslam::Result;
use std::path::Path;

/// A Markdown document under construction.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Markdown {
    text: String,
}

/// Escapes the characters that would break a table cell.
fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

impl Markdown {
    /// A document starting with a level-1 heading.
    pub fn new(title: &str) -> Self {
        let mut m = Markdown::default();
        m.heading(1, title);
        m
    }

    /// A heading of `level` 1–6 (clamped).
    pub fn heading(&mut self, level: usize, text: &str) -> &mut Self {
        let hashes = "#".repeat(level.clamp(1, 6));
        self.text.push_str(&format!("{hashes} {text}\n\n"));
        self
    }

    /// A paragraph.
    pub fn paragraph(&mut self, text: &str) -> &mut Self {
        self.text.push_str(text.trim_end());
        self.text.push_str("\n\n");
        self
    }

    /// A bulleted list.
    pub fn bullets<S: AsRef<str>>(&mut self, items: &[S]) -> &mut Self {
        for item in items {
            self.text.push_str(&format!("- {}\n", item.as_ref()));
        }
        self.text.push('\n');
        self
    }

    /// A table; rows shorter than the header are padded with empty cells.
    pub fn table<S: AsRef<str>>(&mut self, header: &[S], rows: &[Vec<String>]) -> &mut Self {
        let head: Vec<String> = header.iter().map(|h| cell(h.as_ref())).collect();
        self.text.push_str(&format!("| {} |\n", head.join(" | ")));
        self.text
            .push_str(&format!("|{}\n", "---|".repeat(head.len())));
        for row in rows {
            let mut cells: Vec<String> = row.iter().map(|c| cell(c)).collect();
            cells.resize(head.len().max(cells.len()), String::new());
            self.text.push_str(&format!("| {} |\n", cells.join(" | ")));
        }
        self.text.push('\n');
        self
    }

    /// An image with alternative text, `path` relative to the document.
    pub fn image(&mut self, alt: &str, path: &str) -> &mut Self {
        self.text.push_str(&format!("![{alt}]({path})\n\n"));
        self
    }

    /// A fenced code block.
    pub fn code_block(&mut self, text: &str) -> &mut Self {
        self.text
            .push_str(&format!("```\n{}\n```\n\n", text.trim_end()));
        self
    }

    /// The document so far.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// Writes the document to `path`.
    ///
    /// # Errors
    /// [`octoslam::Error::Io`] when the file cannot be written.
    pub fn write(&self, path: &Path) -> Result<()> {
        std::fs::write(path, &self.text)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builds_a_document() {
        let mut m = Markdown::new("Report");
        m.paragraph("Text.")
            .table(
                &["a", "b|c"],
                &[vec!["1".into()], vec!["x|y".into(), "2".into()]],
            )
            .image("plot", "plots/a.png")
            .bullets(&["one"])
            .code_block("cmd\n");
        let expect = "# Report\n\nText.\n\n| a | b\\|c |\n|---|---|\n| 1 |  |\n| x\\|y | 2 |\n\n\
                      ![plot](plots/a.png)\n\n- one\n\n```\ncmd\n```\n\n";
        assert_eq!(m.as_str(), expect);
    }
}
