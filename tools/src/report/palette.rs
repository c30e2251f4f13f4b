//! Colours of the plots: series colours in a fixed order (black first, for ground truth).

use plotters::style::RGBColor;

/// Series colours: black, blue, vermilion, bluish green, reddish purple, orange, sky blue
/// (Okabe–Ito, distinguishable with colour-vision deficiencies).
const SERIES: [RGBColor; 7] = [
    RGBColor(0, 0, 0),
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// The colour of series `i` (cycling).
pub(crate) fn series_color(i: usize) -> RGBColor {
    SERIES[i % SERIES.len()]
}
