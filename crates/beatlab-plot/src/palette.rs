//! Colours: the ten-colour series palette, the viridis colour map for maps,
//! and the fixed colours of frames, grids and special map cells.
//!
//! The series palette is matplotlib's "tab10" (distinguishable, also in
//! print); marker shapes cycle with the colour index so that series stay
//! distinguishable in greyscale. Viridis is perceptually uniform and
//! readable by colour-blind readers; it is evaluated with a degree-6
//! polynomial fit (error < 1/255 per channel).

use plotters::style::RGBColor;

/// Matplotlib's tab10 palette.
const TAB10: [RGBColor; 10] = [
    RGBColor(0x1f, 0x77, 0xb4),
    RGBColor(0xff, 0x7f, 0x0e),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x94, 0x67, 0xbd),
    RGBColor(0x8c, 0x56, 0x4b),
    RGBColor(0xe3, 0x77, 0xc2),
    RGBColor(0x7f, 0x7f, 0x7f),
    RGBColor(0xbc, 0xbd, 0x22),
    RGBColor(0x17, 0xbe, 0xcf),
];

/// The palette colour for index `i` (modulo 10).
pub fn series_color(i: usize) -> RGBColor {
    TAB10[i % TAB10.len()]
}

/// Axis frame, ticks and text.
pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
/// Major grid lines.
pub const GRID: RGBColor = RGBColor(0xdd, 0xdd, 0xdd);
/// Minor grid lines.
pub const GRID_MINOR: RGBColor = RGBColor(0xee, 0xee, 0xee);
/// Annotation lines and markers on line panels.
pub const ANNOTATION: RGBColor = RGBColor(0x33, 0x33, 0x33);
/// Background of `+inf` map cells (hatched with [`INF_HATCH`]).
pub const INF_FILL: RGBColor = RGBColor(0xff, 0xff, 0xff);
/// Hatching of `+inf` map cells.
pub const INF_HATCH: RGBColor = RGBColor(0x99, 0x99, 0x99);
/// `NaN` / not-representable map cells.
pub const NAN_FILL: RGBColor = RGBColor(0xcc, 0xcc, 0xcc);

/// Viridis at `t` in `[0, 1]` (clamped) as RGB bytes.
pub fn viridis(t: f64) -> [u8; 3] {
    const C: [[f64; 3]; 7] = [
        [
            0.277_727_327_223_417_7,
            0.005_407_344_544_966_578,
            0.334_099_805_335_306_1,
        ],
        [
            0.105_093_043_108_577_4,
            1.404_613_529_898_575,
            1.384_590_162_594_685,
        ],
        [
            -0.330_861_828_725_556_3,
            0.214_847_559_468_213,
            0.095_095_163_028_236_59,
        ],
        [
            -4.634_230_498_983_486,
            -5.799_100_973_351_585,
            -19.332_440_956_279_87,
        ],
        [
            6.228_269_936_347_081,
            14.179_933_366_805_09,
            56.690_552_600_681_05,
        ],
        [
            4.776_384_997_670_288,
            -13.745_145_377_746_01,
            -65.353_032_633_372_34,
        ],
        [
            -5.435_455_855_934_631,
            4.645_852_612_178_535,
            26.312_435_249_583_2,
        ],
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let mut out = [0u8; 3];
    for (ch, o) in out.iter_mut().enumerate() {
        let v = C.iter().rev().fold(0.0, |acc, c| acc * t + c[ch]);
        *o = (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    }
    out
}

/// Marker shapes, cycled by palette index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
    TriangleDown,
}

/// The marker shape for palette index `i`.
pub fn marker_for(i: usize) -> Marker {
    const SHAPES: [Marker; 5] = [
        Marker::Circle,
        Marker::Square,
        Marker::Triangle,
        Marker::Diamond,
        Marker::TriangleDown,
    ];
    SHAPES[i % SHAPES.len()]
}
