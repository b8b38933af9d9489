//! Pop-up menus on the screen, as freeglut's main loop runs them
//! (`fgCheckActiveMenu`, `fghCheckMenuStatus`, `fghActivateMenu`,
//! `fgDeactivateMenu`): a press of a button with a menu attached opens it at
//! the pointer (the mouse callback is not called); the entry under the pointer
//! is lit and a sub-menu opens beside its entry; releasing or clicking over an
//! entry closes the menus and calls the menu's callback with its value, a
//! press elsewhere closes them. Each open menu is an override-redirect window
//! with a GL context of its own, drawn by [`Menu::draw`]. Headless there is no
//! pointer, so menus exist and can be queried but never open.
//!
//! One difference: freeglut takes a button's position in the window for a
//! position on the screen, so its menus see a release or press in the window
//! that opened them where it is only when that window is at the screen's
//! origin (elsewhere, releasing after a drag chooses nothing there). gerel
//! uses the screen position the X server reports.

use super::menu::{EntryKind, Menu, MenuFn, MenuStatusFn, popup_position, submenu_position};
use super::runtime::{Backend, Glut};
use super::surface::{Surface, WindowEvent};
use std::ffi::c_int;

/// One open menu.
pub struct OpenMenu<C> {
    /// Its menu's id.
    pub menu: c_int,
    /// Its window's place on the screen and size.
    pub position: (i32, i32),
    size: (i32, i32),
    /// The lit entry.
    highlight: Option<usize>,
    context: C,
    surface: Box<dyn Surface>,
}

impl<C> OpenMenu<C> {
    /// The window system's id of its window.
    pub fn native_id(&self) -> Option<u32> {
        self.surface.native_id()
    }
}

/// A callback the menus' state asks for, run once GLUT's state is released.
#[allow(missing_docs)]
pub enum MenuCall {
    /// `glutMenuStateFunc` and `glutMenuStatusFunc`, with the menu and window
    /// current while they run.
    Status {
        in_use: bool,
        pointer: (c_int, c_int),
        menu: c_int,
        window: c_int,
        state_fn: Option<super::callback::IntFn>,
        status_fn: Option<MenuStatusFn>,
    },
    /// A chosen entry: the menu's callback with its value, the menu and the
    /// window it was opened from current.
    Choose { callback: MenuFn, value: c_int, menu: c_int, window: c_int },
}

impl<B: Backend> Glut<B> {
    /// `glutCreateMenu` takes a window id, as freeglut's menus are windows
    /// (so a program's later windows have the ids they have with freeglut).
    pub fn take_menu_window_id(&mut self) {
        self.next_id += 1;
    }

    /// Menu `menu` is going: no button of any window opens it any more.
    pub fn forget_menu(&mut self, menu: c_int) {
        for id in self.window_ids() {
            if let Some(w) = self.window(id) {
                for b in &mut w.menu_buttons {
                    if *b == menu {
                        *b = 0;
                    }
                }
            }
        }
    }

    /// Whether a menu is open.
    pub fn menu_in_use(&self) -> bool {
        !self.open_menus.is_empty()
    }

    /// A pointer event, as the menus see it: `None` when they leave it to the
    /// window's callbacks, else the callbacks to run instead. A negative `id`
    /// is an event of an open menu's own window, −1 the first.
    pub fn menu_pointer(&mut self, id: c_int, event: &WindowEvent) -> Option<Vec<MenuCall>> {
        let own = id < 0;
        let (button, pointer, root) = match *event {
            WindowEvent::Button { down, button, x, y, root, .. } => (Some((button, down)), (x, y), root),
            WindowEvent::Motion { x, y, root, .. } => (None, (x, y), root),
            WindowEvent::Crossing { entered: false, root } if own => (None, (0, 0), root),
            WindowEvent::Expose if own => {
                for level in 0..self.open_menus.len() {
                    self.draw_menu(level);
                }
                return Some(Vec::new());
            }
            _ => return own.then(Vec::new),
        };
        let mut calls = Vec::new();
        let mut handled = false;
        if self.menu_in_use() {
            let over = self.follow_pointer(root);
            let Some((_, down)) = button else { return Some(calls) };
            handled = true;
            if over.is_some() {
                // freeglut chooses the lit entry of the menu whose window the
                // event came to: while a button drags, the window that opened
                // the menus has the pointer, so a release over a sub-menu
                // chooses nothing there (its entry in the first menu is a
                // sub-menu); a click in the sub-menu's window chooses.
                let level = if own { (-id - 1) as usize } else { 0 };
                let Some(open) = self.open_menus.get(level) else { return Some(calls) };
                let menu = open.menu;
                let lit = open.highlight.and_then(|e| self.menus.get(menu).map(|m| (m.entries[e].kind, m.callback)));
                if let Some((EntryKind::Value(value), callback)) = lit {
                    let window = self.menu_parent.unwrap_or(0);
                    // Closing makes the first menu current for the status
                    // callbacks, and freeglut leaves it so for the choice.
                    let first = self.open_menus[0].menu;
                    let reported = self.menus.state_fn.is_some() || self.menus.status_fn.is_some();
                    let menu = if reported { first } else { menu };
                    calls.extend(self.close_menus());
                    calls.extend(callback.map(|callback| MenuCall::Choose { callback, value, menu, window }));
                }
                // A click on an entry never reopens the menu.
                return Some(calls);
            }
            if down {
                calls.extend(self.close_menus());
            }
        }
        if let Some((button @ 0..=2, true)) = button
            && !own
            && let Some(w) = self.window(id)
            && let menu @ 1.. = w.menu_buttons[button as usize]
        {
            let (x, y) = pointer;
            if x > 0 && y > 0 && x < w.size.0 && y < w.size.1 {
                calls.extend(self.open_menu(id, menu, pointer, root));
                handled = true;
            }
        }
        (handled || own).then_some(calls)
    }

    /// `fghActivateMenu`: menu `menu` of window `window`, opened at `root`.
    fn open_menu(&mut self, window: c_int, menu: c_int, pointer: (c_int, c_int), root: (i32, i32)) -> Vec<MenuCall> {
        let Some(size) = self.menus.get(menu).map(Menu::size) else { return Vec::new() };
        let position = popup_position(root, size, self.screen_size());
        if !self.open_level(menu, position, size) {
            return Vec::new();
        }
        self.menu_parent = Some(window);
        self.follow_pointer(root);
        vec![self.status_call(true, pointer, menu, window)]
    }

    fn status_call(&self, in_use: bool, pointer: (c_int, c_int), menu: c_int, window: c_int) -> MenuCall {
        MenuCall::Status {
            in_use,
            pointer,
            menu,
            window,
            state_fn: self.menus.state_fn,
            status_fn: self.menus.status_fn,
        }
    }

    /// A window for `menu` at `position`, drawn; false without a display.
    fn open_level(&mut self, menu: c_int, position: (i32, i32), size: (i32, i32)) -> bool {
        let Some(display) = self.x11.clone() else { return false };
        let Some(surface) = display.create_popup(position, size) else { return false };
        let Some(context) = self.backend.create_context(size.0 as usize, size.1 as usize, true, 0, true, false) else {
            return false;
        };
        self.open_menus.push(OpenMenu { menu, position, size, highlight: None, context, surface });
        self.draw_menu(self.open_menus.len() - 1);
        true
    }

    /// `fgDisplayMenu` for the open menu at `level`, then the current
    /// window's context current again.
    fn draw_menu(&mut self, level: usize) {
        let Some(open) = self.open_menus.get_mut(level) else { return };
        let Some(menu) = self.menus.get(open.menu) else { return };
        self.backend.make_current(&mut open.context);
        menu.draw(self.backend.gl(&mut open.context), open.highlight);
        self.backend.swap_buffers(&mut open.context);
        let surface = &mut open.surface;
        self.backend.with_frame(&mut open.context, &mut |frame| surface.present(frame));
        let id = self.current_id();
        self.set_window(id);
    }

    /// `fghCheckMenuStatus`: light the entry under `root`, opening its
    /// sub-menu and closing others; the open menu and entry it is over.
    fn follow_pointer(&mut self, root: (i32, i32)) -> Option<(usize, usize)> {
        // The deepest menu first: sub-menus overlap their parents.
        for level in (0..self.open_menus.len()).rev() {
            let open = &self.open_menus[level];
            let Some(menu) = self.menus.get(open.menu) else { continue };
            let Some(entry) = menu.entry_at(root.0 - open.position.0, root.1 - open.position.1) else { continue };
            let kind = menu.entries[entry].kind;
            let entry_height = menu.entry_height();
            if open.highlight != Some(entry) {
                self.close_levels(level + 1);
                self.open_menus[level].highlight = Some(entry);
                self.draw_menu(level);
            }
            if let EntryKind::SubMenu(Some(sub)) = kind
                && self.open_menus.len() == level + 1
                && let Some(size) = self.menus.get(sub).map(Menu::size)
            {
                let parent = &self.open_menus[level];
                let position =
                    submenu_position(parent.position, parent.size, entry_height, entry, size, self.screen_size());
                self.open_level(sub, position, size);
            }
            return Some((level, entry));
        }
        // Over no entry: unlight those whose sub-menu is not open.
        for level in 0..self.open_menus.len() {
            let has_open_submenu = level + 1 < self.open_menus.len();
            if self.open_menus[level].highlight.is_some() && !has_open_submenu {
                self.open_menus[level].highlight = None;
                self.draw_menu(level);
            }
        }
        None
    }

    /// `fgDeactivateMenu`: every open menu closed; the status callbacks.
    pub fn close_menus(&mut self) -> Vec<MenuCall> {
        let Some(first) = self.open_menus.first().map(|m| m.menu) else { return Vec::new() };
        self.close_levels(0);
        let window = self.menu_parent.take().unwrap_or(0);
        let pointer = self.x11.as_ref().and_then(|d| d.pointer()).unwrap_or((0, 0));
        let origin = self.window(window).map_or((0, 0), |w| w.position);
        vec![self.status_call(false, (pointer.0 - origin.0, pointer.1 - origin.1), first, window)]
    }

    /// The open menus from `level` on closed, their contexts let go.
    fn close_levels(&mut self, level: usize) {
        for mut open in self.open_menus.drain(level.min(self.open_menus.len())..) {
            self.backend.destroy(&mut open.context);
        }
        let id = self.current_id();
        self.set_window(id);
    }

    fn screen_size(&self) -> (i32, i32) {
        self.x11.as_ref().map_or(super::runtime::HEADLESS_SCREEN, |d| d.screen_size())
    }
}
