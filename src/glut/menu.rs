//! GLUT's pop-up menus as freeglut 3.4 keeps and draws them (`fg_menu.c`):
//! menus of labelled entries and sub-menus, their size from their font, the
//! entry under a point, and the box drawn with GL as freeglut draws it (so a
//! menu looks the same on gerel and on freeglut with Mesa). Opening them on a
//! button and following the pointer is the main loop's (`runtime.rs`).

use super::fonts::{self, BitmapFont};
use crate::gl::Gl;
use crate::state::enums::{Capability, MatrixMode, PrimitiveMode};
use std::ffi::c_int;

/// `void (*)(int, int, int)`: `glutMenuStatusFunc` (status, x, y).
pub use super::callback::Int3Fn as MenuStatusFn;
/// `void (*)(int)`: a menu's callback, given the chosen entry's value.
pub use super::callback::IntFn as MenuFn;

/// freeglut's `FREEGLUT_MENU_BORDER`.
pub const BORDER: i32 = 2;

/// What choosing an entry does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EntryKind {
    /// Calls the menu's callback with this value.
    Value(c_int),
    /// Opens this menu beside it (`None` once that menu is destroyed: the
    /// entry stays, as in freeglut, and opens nothing).
    SubMenu(Option<c_int>),
}

/// One entry.
#[derive(Clone, Debug)]
pub struct Entry {
    /// Its label's bytes.
    pub label: Vec<u8>,
    /// What it does.
    pub kind: EntryKind,
}

/// One menu.
pub struct Menu {
    /// GLUT's menu id (1, 2, …).
    pub id: c_int,
    /// `glutCreateMenu`'s callback.
    pub callback: Option<MenuFn>,
    /// Entries, top to bottom (GLUT numbers them from 1).
    pub entries: Vec<Entry>,
    /// `glutSetMenuFont` (freeglut's default: Helvetica 18).
    pub font: &'static BitmapFont,
    /// `glutSetMenuData`.
    pub user_data: usize,
    /// `glutMenuDestroyFunc`.
    pub destroy: Option<super::callback::VoidFn>,
}

impl Menu {
    /// A menu with no entries.
    pub fn new(id: c_int, callback: Option<MenuFn>, font: &'static BitmapFont) -> Menu {
        Menu { id, callback, entries: Vec::new(), font, user_data: 0, destroy: None }
    }

    /// `FREEGLUT_MENUENTRY_HEIGHT`: a line of the font and the border.
    pub fn entry_height(&self) -> i32 {
        self.font.height + BORDER
    }

    /// `fghCalculateMenuBoxSize`: the widest label (and a sub-menu's arrow,
    /// as wide as "_") and the entries' heights, inside the border.
    pub fn size(&self) -> (i32, i32) {
        let arrow = fonts::bitmap_length(self.font, b"_");
        let width = self
            .entries
            .iter()
            .map(|e| {
                fonts::bitmap_length(self.font, &e.label)
                    + if matches!(e.kind, EntryKind::SubMenu(_)) { arrow } else { 0 }
            })
            .max()
            .unwrap_or(0);
        (width + 4 * BORDER, self.entries.len() as i32 * self.entry_height() + 2 * BORDER)
    }

    /// The entry (from 0) under `(x, y)` in the menu's own pixels, y down;
    /// `None` on the border or outside (`fghCheckMenuStatus`).
    pub fn entry_at(&self, x: i32, y: i32) -> Option<usize> {
        let (w, h) = self.size();
        let inside = (BORDER..w - BORDER).contains(&x) && (BORDER..h - BORDER).contains(&y);
        let index = ((y - BORDER) / self.entry_height()) as usize;
        (inside && index < self.entries.len()).then_some(index)
    }

    /// `fgDisplayMenu`: the box, with `highlight` lit, into a `width`×`height`
    /// window whose context is current; the caller presents it.
    pub fn draw(&self, gl: &mut dyn Gl, highlight: Option<usize>) {
        let (w, h) = self.size();
        // freeglut pushes the bits it changes; a menu's context is its own.
        for cap in [Capability::DepthTest, Capability::Texture(0), Capability::Lighting, Capability::CullFace] {
            gl.disable(cap);
        }
        gl.viewport(0, 0, w, h);
        gl.matrix_mode(MatrixMode::Projection);
        gl.load_identity();
        gl.ortho(0.0, w as f64, h as f64, 0.0, -1.0, 1.0);
        gl.matrix_mode(MatrixMode::Modelview);
        gl.load_identity();
        let b = BORDER as f32;
        let (wf, hf) = (w as f32, h as f32);
        let strip = |gl: &mut dyn Gl, color: [f32; 4], points: [[f32; 2]; 6]| {
            gl.color4(color[0], color[1], color[2], color[3]);
            gl.begin(PrimitiveMode::QuadStrip);
            for [x, y] in points {
                gl.vertex2(x, y);
            }
            gl.end();
        };
        // The light top-left bevel, then the dark bottom-right one.
        strip(gl, [1.0, 1.0, 1.0, 1.0], [[wf, 0.0], [wf - b, b], [0.0, 0.0], [b, b], [0.0, hf], [b, hf - b]]);
        strip(gl, [0.5, 0.5, 0.5, 1.0], [[0.0, hf], [b, hf - b], [wf, hf], [wf - b, hf - b], [wf, 0.0], [wf - b, b]]);
        let quad = |gl: &mut dyn Gl, color: [f32; 4], [x0, y0, x1, y1]: [f32; 4]| {
            gl.color4(color[0], color[1], color[2], color[3]);
            gl.begin(PrimitiveMode::Quads);
            for [x, y] in [[x0, y0], [x1, y0], [x1, y1], [x0, y1]] {
                gl.vertex2(x, y);
            }
            gl.end();
        };
        // freeglut's X11 pens: black text on grey, the lit entry on white.
        const BACK: [f32; 4] = [0.7, 0.7, 0.7, 1.0];
        const LIT_BACK: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
        const FORE: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
        quad(gl, BACK, [b, b, wf - b, hf - b]);
        let eh = self.entry_height();
        if let Some(i) = highlight {
            let (top, bottom) = ((i as i32 * eh + BORDER) as f32, ((i as i32 + 1) * eh + BORDER) as f32);
            quad(gl, LIT_BACK, [b, top, wf - b, bottom]);
        }
        gl.color4(FORE[0], FORE[1], FORE[2], FORE[3]);
        for (i, entry) in self.entries.iter().enumerate() {
            let i = i as i32;
            // freeglut truncates (height · 0.3 − border) toward zero.
            let baseline = (i + 1) * eh - (eh as f64 * 0.3 - BORDER as f64) as i32;
            gl.raster_pos([(2 * BORDER) as f32, baseline as f32, 0.0, 1.0]);
            fonts::bitmap_string(gl, self.font, &entry.label);
            if matches!(entry.kind, EntryKind::SubMenu(_)) {
                let arrow = fonts::bitmap_width(self.font, b'_' as i32);
                let x_base = (w - 2 - arrow) as f32;
                let y_base = i * eh + BORDER;
                gl.begin(PrimitiveMode::Triangles);
                gl.vertex2(x_base, (y_base + 2 * BORDER) as f32);
                gl.vertex2((w - 2) as f32, (y_base + (eh + BORDER) / 2) as f32);
                gl.vertex2(x_base, (y_base + eh - BORDER) as f32);
                gl.end();
            }
        }
    }
}

/// Every menu, and which is current.
#[derive(Default)]
pub struct Menus {
    menus: Vec<Menu>,
    /// The last id handed out.
    last_id: c_int,
    /// `glutSetMenu` / `glutGetMenu` (0: none).
    pub current: c_int,
    /// `glutMenuStatusFunc`.
    pub status_fn: Option<MenuStatusFn>,
    /// `glutMenuStateFunc`.
    pub state_fn: Option<super::callback::IntFn>,
}

impl Menus {
    /// `glutCreateMenu`: a new menu, made current; its id.
    pub fn create(&mut self, callback: Option<MenuFn>) -> c_int {
        self.last_id += 1;
        self.menus.push(Menu::new(self.last_id, callback, fonts::MENU_FONT));
        self.current = self.last_id;
        self.last_id
    }

    /// Menu `id`, if it exists.
    pub fn get(&self, id: c_int) -> Option<&Menu> {
        self.menus.iter().find(|m| m.id == id)
    }

    /// The ids of every menu.
    pub fn ids(&self) -> Vec<c_int> {
        self.menus.iter().map(|m| m.id).collect()
    }

    /// Menu `id`, if it exists, to change.
    pub fn get_mut(&mut self, id: c_int) -> Option<&mut Menu> {
        self.menus.iter_mut().find(|m| m.id == id)
    }

    /// The current menu, to change.
    pub fn current_mut(&mut self) -> Option<&mut Menu> {
        let id = self.current;
        self.get_mut(id)
    }

    /// `glutDestroyMenu`: the menu removed and every entry opening it left
    /// opening nothing; its destroy callback is returned for the caller to
    /// run (with the menu current), as freeglut does.
    pub fn destroy(&mut self, id: c_int) -> Option<Option<super::callback::VoidFn>> {
        let i = self.menus.iter().position(|m| m.id == id)?;
        let menu = self.menus.remove(i);
        for m in &mut self.menus {
            for e in &mut m.entries {
                if e.kind == EntryKind::SubMenu(Some(id)) {
                    e.kind = EntryKind::SubMenu(None);
                }
            }
        }
        if self.current == id {
            self.current = 0;
        }
        Some(menu.destroy)
    }
}

/// The place of a menu of `size` opened at `at` on a `screen`
/// (`fghActivateMenu`): left of the pointer if it would pass the right edge,
/// above it if it would pass the bottom (not above the top).
pub fn popup_position(at: (i32, i32), size: (i32, i32), screen: (i32, i32)) -> (i32, i32) {
    let x = if at.0 + size.0 > screen.0 { at.0 - size.0 } else { at.0 };
    let y = if at.1 + size.1 > screen.1 { (at.1 - size.1).max(0) } else { at.1 };
    (x, y)
}

/// The place of sub-menu of `size` opened from entry `ordinal` of a menu at
/// `parent` of `parent_size` (`fghCheckMenuStatus`): to the right, or to the
/// left when it would pass the screen's edge; raised when it would pass the
/// bottom.
pub fn submenu_position(
    parent: (i32, i32),
    parent_size: (i32, i32),
    entry_height: i32,
    ordinal: usize,
    size: (i32, i32),
    screen: (i32, i32),
) -> (i32, i32) {
    let mut x = parent.0 + parent_size.0;
    let mut y = parent.1 + ordinal as i32 * entry_height;
    if x + size.0 > screen.0 {
        x = parent.0 - size.0;
    }
    if y + size.1 > screen.1 {
        y = (y - (size.1 - entry_height - 2 * BORDER)).max(0);
    }
    (x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_menu_measures_and_finds_entries_as_freeglut() {
        let mut menus = Menus::default();
        let id = menus.create(None);
        assert_eq!((id, menus.current), (1, 1));
        let m = menus.current_mut().unwrap();
        m.entries.push(Entry { label: b"Red".to_vec(), kind: EntryKind::Value(1) });
        m.entries.push(Entry { label: b"More".to_vec(), kind: EntryKind::SubMenu(Some(2)) });
        let eh = m.entry_height();
        assert_eq!(eh, 23 + BORDER, "Helvetica 18 is 23 rows");
        let (w, h) = m.size();
        assert_eq!(h, 2 * eh + 2 * BORDER);
        assert!(w >= fonts::bitmap_length(m.font, b"More") + 4 * BORDER);
        assert_eq!(m.entry_at(BORDER, BORDER), Some(0));
        assert_eq!(m.entry_at(BORDER - 1, BORDER), None);
        assert_eq!(m.entry_at(BORDER, BORDER + eh), Some(1));
        assert_eq!(m.entry_at(w - BORDER, BORDER), None);
        assert_eq!(m.entry_at(BORDER, h - BORDER), None);
        assert!(menus.destroy(2).is_none(), "no menu 2");
        assert!(menus.destroy(1).is_some());
        assert_eq!(menus.current, 0);
    }

    #[test]
    fn popups_stay_on_the_screen() {
        assert_eq!(popup_position((10, 10), (100, 50), (640, 480)), (10, 10));
        assert_eq!(popup_position((600, 470), (100, 50), (640, 480)), (500, 420));
        assert_eq!(popup_position((0, 20), (10, 100), (640, 60)), (0, 0));
        assert_eq!(submenu_position((10, 10), (100, 54), 25, 1, (80, 54), (640, 480)), (110, 35));
        assert_eq!(submenu_position((500, 10), (100, 54), 25, 0, (80, 54), (640, 480)), (420, 10));
    }
}
