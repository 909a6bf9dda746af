//! Two frames side by side in one picture: each rendered headless at the same size (the
//! renderer's tree buffer forgotten before each, so two trees that share an id never mix),
//! then joined left | right into an image twice as wide. For comparing two plans on one map
//! (RRT beside T-RRT).

use super::frame::FrameDesc;
use super::gpu::RenderError;
use super::offscreen::Headless;
use image::RgbaImage;

/// Renders `left` and `right` at `width × height` each and joins them: the picture is
/// `2 · width × height`.
pub fn render_side_by_side(
    headless: &mut Headless,
    left: &FrameDesc<'_>,
    right: &FrameDesc<'_>,
    width: u32,
    height: u32,
) -> Result<RgbaImage, RenderError> {
    let mut render = |frame: &FrameDesc<'_>| {
        headless.renderer.forget_tree();
        headless.render(frame, width, height)
    };
    let left = render(left)?;
    let right = render(right)?;
    join_side_by_side(&left, &right)
}

/// `left` and `right` in one picture, `left` first; they must be equally tall.
pub fn join_side_by_side(left: &RgbaImage, right: &RgbaImage) -> Result<RgbaImage, RenderError> {
    let (lw, lh) = left.dimensions();
    let (rw, rh) = right.dimensions();
    let width = lw.checked_add(rw).filter(|_| lh == rh);
    let Some(width) = width else {
        return Err(RenderError::Size {
            width: lw.saturating_add(rw),
            height: lh.max(rh),
            reason: format!("side by side pictures must be equally tall, not {lh} and {rh}"),
        });
    };
    let mut joined = RgbaImage::new(width, lh);
    image::imageops::replace(&mut joined, left, 0, 0);
    image::imageops::replace(&mut joined, right, i64::from(lw), 0);
    Ok(joined)
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    #[test]
    fn joining_puts_left_then_right_and_refuses_unequal_heights() {
        let left = RgbaImage::from_pixel(3, 2, Rgba([10, 20, 30, 255]));
        let right = RgbaImage::from_pixel(5, 2, Rgba([200, 100, 0, 255]));
        let joined = join_side_by_side(&left, &right).expect("equal heights");
        assert_eq!(joined.dimensions(), (8, 2));
        assert_eq!(joined.get_pixel(2, 1), &Rgba([10, 20, 30, 255]));
        assert_eq!(joined.get_pixel(3, 0), &Rgba([200, 100, 0, 255]));
        assert_eq!(joined.get_pixel(7, 1), &Rgba([200, 100, 0, 255]));
        let short = RgbaImage::new(3, 1);
        assert!(matches!(
            join_side_by_side(&left, &short),
            Err(RenderError::Size { .. })
        ));
    }
}
