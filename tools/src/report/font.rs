//! The one font of the plots, DejaVu Sans (assets/fonts, Bitstream Vera licence), registered with
//! plotters' `ab_glyph` text renderer once per process as the `sans-serif` family.

use octoslam::{Error, Result};
use plotters::style::{register_font, FontStyle};
use std::sync::OnceLock;

static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The family name plots ask for.
pub(crate) const FAMILY: &str = "sans-serif";

/// Registers the font (first call) and reports whether that worked.
///
/// # Errors
/// [`Error::Format`] if the embedded font cannot be parsed (a broken build).
pub(crate) fn ensure_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok());
    if ok {
        Ok(())
    } else {
        Err(Error::format(
            "the embedded DejaVu Sans font could not be parsed",
        ))
    }
}

/// Turns a plotters error into ours.
pub(crate) fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Io(std::io::Error::other(format!("drawing a plot: {e}")))
}
