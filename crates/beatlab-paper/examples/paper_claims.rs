//! Prints the paper's claims with beatlab's verdicts.
fn main() -> Result<(), beatlab::Error> {
    let t = std::time::Instant::now();
    let study = beatlab_paper::PaperStudy::run(&Default::default())?;
    eprintln!("study took {:?}", t.elapsed());
    for c in &study.claims {
        println!("[{}] {}\n  {}\n", c.verdict.as_str(), c.claim, c.evidence);
    }
    for n in &study.paper_numbers {
        if !n.matches {
            println!("MISMATCH {n:?}");
        }
    }
    Ok(())
}
