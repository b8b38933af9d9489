//! A headless window and its sub-windows as one picture: what an X server
//! shows of a tree of windows — each sub-window's pixels over its parent's,
//! at its position, clipped to its parent (and so to every ancestor). With a
//! display the server does this itself; headless, the PNG of a top-level
//! window is composed here whenever a window of its tree presents.

use crate::raster::framebuffer::Frame;

/// A rectangle of the top-level window's pixels, y down: `x0..x1` × `y0..y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    x0: i32,
    y0: i32,
    x1: i32,
    y1: i32,
}

impl Rect {
    /// `size` pixels from `origin` (a negative size: empty).
    fn at(origin: (i32, i32), size: (i32, i32)) -> Rect {
        let end = |o: i32, n: i32| o.saturating_add(n.max(0));
        Rect { x0: origin.0, y0: origin.1, x1: end(origin.0, size.0), y1: end(origin.1, size.1) }
    }

    fn intersect(self, o: Rect) -> Rect {
        Rect { x0: self.x0.max(o.x0), y0: self.y0.max(o.y0), x1: self.x1.min(o.x1), y1: self.y1.min(o.y1) }
    }
}

/// Where a window's pixels land in its top-level window: its origin, and the
/// part of it that its ancestors let show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Placement {
    origin: (i32, i32),
    visible: Rect,
}

impl Placement {
    /// A top-level window of `size`.
    pub fn top(size: (i32, i32)) -> Placement {
        Placement { origin: (0, 0), visible: Rect::at((0, 0), size) }
    }

    /// Nothing of the window shows (it lies wholly outside an ancestor).
    pub fn is_hidden(&self) -> bool {
        self.visible.x0 >= self.visible.x1 || self.visible.y0 >= self.visible.y1
    }

    /// A sub-window of this one at `position` (in this window's pixels, y
    /// down, as `glutCreateSubWindow` and `glutPositionWindow` take it) of `size`.
    pub fn child(&self, position: (i32, i32), size: (i32, i32)) -> Placement {
        let origin = (self.origin.0.saturating_add(position.0), self.origin.1.saturating_add(position.1));
        Placement { origin, visible: Rect::at(origin, size).intersect(self.visible) }
    }
}

/// The composed picture, top row first.
pub struct Canvas {
    width: usize,
    height: usize,
    pixels: Vec<[u8; 4]>,
}

impl Canvas {
    /// A black `width`×`height` picture.
    pub fn new(width: usize, height: usize) -> Canvas {
        Canvas { width, height, pixels: vec![[0, 0, 0, 255]; width * height] }
    }

    /// Paint what a window shows (`frame`) where it is placed; pixels the
    /// frame does not have (a size not yet applied) leave those below.
    pub fn paint(&mut self, frame: Frame<'_>, at: Placement) {
        let clip = at.visible.intersect(Rect::at((0, 0), (self.width as i32, self.height as i32)));
        if clip.x0 >= clip.x1 {
            return;
        }
        for y in clip.y0.max(0)..clip.y1 {
            let Some(row) = frame.row((y - at.origin.1) as usize) else { break };
            let from = (clip.x0 - at.origin.0) as usize;
            let to = ((clip.x1 - at.origin.0) as usize).min(row.len());
            if from >= to {
                continue;
            }
            let start = y as usize * self.width + clip.x0 as usize;
            self.pixels[start..start + (to - from)].copy_from_slice(&row[from..to]);
        }
    }

    /// The picture as a frame to present.
    pub fn frame(&self) -> Frame<'_> {
        Frame { pixels: &self.pixels, width: self.width, height: self.height, top_row_first: true }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(width: usize, height: usize, value: u8) -> Vec<[u8; 4]> {
        vec![[value, value, value, 255]; width * height]
    }

    /// Each pixel's value, as rows of text (one digit a pixel).
    fn picture(c: &Canvas) -> Vec<String> {
        (0..c.height)
            .map(|y| c.pixels[y * c.width..(y + 1) * c.width].iter().map(|p| (b'0' + p[0]) as char).collect())
            .collect()
    }

    #[test]
    fn sub_windows_cover_their_parent_clipped_to_every_ancestor() {
        let top = Placement::top((8, 5));
        let mut canvas = Canvas::new(8, 5);
        let parent = solid(8, 5, 1);
        canvas.paint(Frame { pixels: &parent, width: 8, height: 5, top_row_first: true }, top);
        // A child at (2, 1), 4×3; its own child at (2, 1) in it, 5×5: cut at
        // the child's right and bottom edges (the top level's would allow more).
        let child = top.child((2, 1), (4, 3));
        canvas.paint(Frame { pixels: &solid(4, 3, 2), width: 4, height: 3, top_row_first: true }, child);
        let grandchild = child.child((2, 1), (5, 5));
        canvas.paint(Frame { pixels: &solid(5, 5, 3), width: 5, height: 5, top_row_first: true }, grandchild);
        // A child partly left of and above the top level, bottom row first.
        let bottom_up: Vec<[u8; 4]> = [5u8, 5, 4, 4].iter().map(|&v| [v, v, v, 255]).collect();
        let corner = top.child((-1, -1), (2, 2));
        canvas.paint(Frame { pixels: &bottom_up, width: 2, height: 2, top_row_first: false }, corner);
        assert_eq!(picture(&canvas), ["51111111", "11222211", "11223311", "11223311", "11111111"]);
    }

    #[test]
    fn a_window_wholly_outside_or_frames_smaller_than_placed_paint_only_what_exists() {
        let top = Placement::top((4, 3));
        let mut canvas = Canvas::new(4, 3);
        canvas.paint(Frame { pixels: &solid(4, 3, 1), width: 4, height: 3, top_row_first: true }, top);
        for position in [(4, 0), (0, 3), (-9, 0), (i32::MAX, i32::MAX), (i32::MIN, 0)] {
            canvas.paint(
                Frame { pixels: &solid(2, 2, 7), width: 2, height: 2, top_row_first: true },
                top.child(position, (2, 2)),
            );
        }
        // Placed 3×3 but its frame is 1×1 (a resize not yet applied).
        canvas.paint(
            Frame { pixels: &solid(1, 1, 2), width: 1, height: 1, top_row_first: true },
            top.child((1, 1), (3, 3)),
        );
        assert_eq!(picture(&canvas), ["1111", "1211", "1111"]);
    }
}
