//! The study report as a small document model, rendered to Markdown
//! ([`markdown`]) and to one self-contained HTML file ([`html`]) from the
//! same blocks, so the two never disagree.

pub mod html;
pub mod markdown;

mod content;

pub use content::build;

/// A block of the report.
#[derive(Debug, Clone)]
pub enum Block {
    /// A heading of level 1–3.
    Heading(u8, String),
    /// A paragraph (plain text; `code` in backticks is kept as code).
    Paragraph(String),
    /// A figure: file name (relative to the report) and caption.
    Image { file: String, caption: String },
    /// A table with a header row; `verdict_column` cells are coloured in HTML.
    Table {
        head: Vec<String>,
        rows: Vec<Vec<String>>,
        verdict_column: Option<usize>,
    },
    /// A bulleted list.
    List(Vec<String>),
}
