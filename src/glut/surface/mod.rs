//! Where a presented frame goes. Headless: a PNG file. (A window on X11 is the
//! next surface; it implements the same trait.)

pub mod headless;

/// Receives every frame a window presents (`glutSwapBuffers`, or `glFlush` in a
/// single-buffered window).
pub trait Surface {
    /// Show (or store) a frame: RGBA bytes, bottom row first, `width`×`height`.
    fn present(&mut self, rgba_bottom_up: &[u8], width: usize, height: usize);
}
