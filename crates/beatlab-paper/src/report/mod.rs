//! The study report as a small document model, rendered to Markdown
//! ([`markdown`]) and to one self-contained HTML file ([`html`]) from the
//! same blocks, so the two never disagree.
//!
//! Plain text and markup only: [`build`] takes the study and the list of
//! Fig. 2's panels ([`Panel`]: file stem and caption, in the paper's order)
//! from the caller that draws them; [`html::render`] takes the PNG bytes of
//! every image by file name. Files the report links to, relative to it:
//! `figure.png`, `beat_period_map.png`, `parameter_sweeps.png`,
//! `panels/<stem>.png`, `results.json` and `data/`.

pub mod html;
pub mod markdown;

mod content;

pub use content::build;

/// One panel of Fig. 2 as the caller drew it: the image
/// `panels/<stem>.png`, and what it shows (the caption after `Fig. 2(k): `).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Panel {
    /// File stem under `panels/`.
    pub stem: String,
    /// What the panel shows.
    pub caption: String,
}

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
