//! One self-contained HTML file: figures embedded as base64 PNG data URIs,
//! inline CSS, no scripts and no network fetches.

use super::Block;
use base64::Engine as _;
use std::collections::HashMap;

/// The report as HTML; `images` maps each figure's file name to its PNG bytes.
pub fn render(title: &str, blocks: &[Block], images: &HashMap<String, &[u8]>) -> String {
    let mut s = String::new();
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    s.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    s.push_str(&format!(
        "<title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<main>\n",
        esc(title)
    ));
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                s.push_str(&format!("<h{level}>{}</h{level}>\n", inline(text)))
            }
            Block::Paragraph(text) => s.push_str(&format!("<p>{}</p>\n", inline(text))),
            Block::Image { file, caption } => {
                let src = match images.get(file) {
                    Some(png) => format!(
                        "data:image/png;base64,{}",
                        base64::engine::general_purpose::STANDARD.encode(png)
                    ),
                    None => esc(file),
                };
                s.push_str(&format!(
                    "<figure><img src=\"{src}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                    esc(caption),
                    inline(caption)
                ));
            }
            Block::Table {
                head,
                rows,
                verdict_column,
            } => {
                s.push_str("<div class=\"table\"><table>\n<thead><tr>");
                for h in head {
                    s.push_str(&format!("<th>{}</th>", inline(h)));
                }
                s.push_str("</tr></thead>\n<tbody>\n");
                for r in rows {
                    s.push_str("<tr>");
                    for (i, c) in r.iter().enumerate() {
                        let class = match (verdict_column, c.as_str()) {
                            (Some(v), "holds" | "yes") if *v == i => " class=\"ok\"",
                            (Some(v), "partly holds") if *v == i => " class=\"partly\"",
                            (Some(v), "does not hold" | "no") if *v == i => " class=\"bad\"",
                            _ => "",
                        };
                        s.push_str(&format!("<td{class}>{}</td>", inline(c)));
                    }
                    s.push_str("</tr>\n");
                }
                s.push_str("</tbody></table></div>\n");
            }
            Block::List(items) => {
                s.push_str("<ul>\n");
                for i in items {
                    s.push_str(&format!("<li>{}</li>\n", inline(i)));
                }
                s.push_str("</ul>\n");
            }
        }
    }
    s.push_str("</main>\n</body>\n</html>\n");
    s
}

/// Escapes HTML special characters.
pub fn esc(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Escapes, then turns `code` spans and **bold** into elements.
fn inline(t: &str) -> String {
    let e = esc(t);
    let mut out = String::new();
    for (i, part) in e.split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<code>{part}</code>"));
        } else {
            let mut bold = false;
            for (k, seg) in part.split("**").enumerate() {
                if k > 0 {
                    out.push_str(if bold { "</strong>" } else { "<strong>" });
                    bold = !bold;
                }
                out.push_str(seg);
            }
            if bold {
                out.push_str("</strong>");
            }
        }
    }
    out
}

const CSS: &str = "
body{margin:0;background:#fafafa;color:#1d1d1f;font:16px/1.55 -apple-system,'Segoe UI',Roboto,'DejaVu Sans',Helvetica,Arial,sans-serif}
main{max-width:1180px;margin:0 auto;padding:24px 28px 64px;background:#fff;box-shadow:0 0 12px rgba(0,0,0,.06)}
h1{font-size:1.9em;margin:.4em 0 .3em}h2{font-size:1.4em;margin-top:1.8em;border-bottom:1px solid #ddd;padding-bottom:.2em}h3{font-size:1.15em;margin-top:1.4em}
figure{margin:1.2em 0;text-align:center}figure img{max-width:100%;height:auto;border:1px solid #e3e3e3}
figcaption{font-size:.92em;color:#555;margin-top:.4em}
.table{overflow-x:auto;margin:1em 0}table{border-collapse:collapse;width:100%;font-size:.92em}
th,td{border:1px solid #ddd;padding:6px 9px;text-align:left;vertical-align:top}th{background:#f2f4f7}
tbody tr:nth-child(even){background:#fbfbfc}
td.ok{background:#e6f4ea;color:#0b5e23;font-weight:600;white-space:nowrap}
td.partly{background:#fff4dc;color:#7a4b00;font-weight:600;white-space:nowrap}
td.bad{background:#fde8e7;color:#8a1c13;font-weight:600;white-space:nowrap}
code{background:#f2f2f4;padding:1px 4px;border-radius:3px;font-size:.92em}
";
