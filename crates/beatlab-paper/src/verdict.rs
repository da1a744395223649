//! Verdicts on the paper's claims: the types that [`crate::claims`] fills
//! and [`crate::study`] carries.

use serde::Serialize;

/// A verdict on a claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// The numbers confirm the claim.
    #[serde(rename = "holds")]
    Holds,
    /// Part of the claim is confirmed, part is contradicted.
    #[serde(rename = "partly holds")]
    PartlyHolds,
    /// The numbers contradict the claim.
    #[serde(rename = "does not hold")]
    DoesNotHold,
}

impl Verdict {
    /// The verdict as text.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Holds => "holds",
            Self::PartlyHolds => "partly holds",
            Self::DoesNotHold => "does not hold",
        }
    }

    pub(crate) fn from_parts(parts: &[bool]) -> Self {
        if parts.iter().all(|p| *p) {
            Self::Holds
        } else if parts.iter().any(|p| *p) {
            Self::PartlyHolds
        } else {
            Self::DoesNotHold
        }
    }
}

/// One claim with its verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Claim {
    /// Short identifier.
    pub id: &'static str,
    /// The claim, quoted from the paper.
    pub claim: &'static str,
    /// Where the paper says it.
    pub source: &'static str,
    /// The verdict.
    pub verdict: Verdict,
    /// What beatlab computed, with numbers.
    pub evidence: String,
}

pub(crate) fn claim(
    id: &'static str,
    source: &'static str,
    text: &'static str,
    verdict: Verdict,
    evidence: String,
) -> Claim {
    Claim {
        id,
        claim: text,
        source,
        verdict,
        evidence,
    }
}
