//! Markdown rendering of the report (GitHub-flavoured tables).

use super::Block;

/// The report as Markdown.
pub fn render(blocks: &[Block]) -> String {
    let mut s = String::new();
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                s.push_str(&"#".repeat(*level as usize));
                s.push(' ');
                s.push_str(text);
                s.push_str("\n\n");
            }
            Block::Paragraph(text) => {
                s.push_str(text);
                s.push_str("\n\n");
            }
            Block::Image { file, caption } => {
                s.push_str(&format!("![{caption}]({file})\n\n*{caption}*\n\n"));
            }
            Block::Table { head, rows, .. } => {
                s.push_str(&row(head));
                s.push_str(&row(&head
                    .iter()
                    .map(|_| "---".to_string())
                    .collect::<Vec<_>>()));
                for r in rows {
                    s.push_str(&row(r));
                }
                s.push('\n');
            }
            Block::List(items) => {
                for i in items {
                    s.push_str(&format!("- {i}\n"));
                }
                s.push('\n');
            }
        }
    }
    s
}

fn row(cells: &[String]) -> String {
    let cells: Vec<String> = cells
        .iter()
        .map(|c| c.replace('|', "\\|").replace('\n', " "))
        .collect();
    format!("| {} |\n", cells.join(" | "))
}
