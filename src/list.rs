//! Display lists: what `glNewList` … `glEndList` record and `glCallList` replays.
//!
//! Vertex commands (most of what a list holds) are stored inline; every other
//! command as a closure that makes the same call again on the context. The
//! context decides which calls are compiled (GL 1.3 §5.4 lists those that are
//! not: queries, client state, pixel store, flush/finish, list management).

use crate::Context;
use crate::state::enums::{ListMode, PrimitiveMode};
use std::collections::BTreeMap;
use std::sync::Arc;

/// `GL_MAX_LIST_NESTING` (Mesa's value): deeper `glCallList`s are ignored.
pub const MAX_LIST_NESTING: u32 = 64;

/// A state command replayed by calling the context again.
pub type Replay = Box<dyn Fn(&mut Context) + Send + Sync>;

/// One recorded command.
pub enum Command {
    /// `glBegin` compiled into a list. Mesa replays a list's vertices as one
    /// indexed draw, and llvmpipe splits indexed quads differently from
    /// immediate ones, so the replayed primitive is marked as list-made.
    Begin(PrimitiveMode),
    /// `glEnd`.
    End,
    /// `glVertex`.
    Vertex([f32; 4]),
    /// `glNormal`.
    Normal([f32; 3]),
    /// `glColor`.
    Color([f32; 4]),
    /// `glMultiTexCoord` (unit 0: `glTexCoord`).
    TexCoord(u8, [f32; 4]),
    /// `glSecondaryColor` (per vertex, as a colour is: see `color_seen`).
    SecondaryColor([f32; 3]),
    /// A compiled `glDrawArrays` / `glDrawElements`: the elements' vertex
    /// commands, replayed as one primitive — or, inside `glBegin`, refused
    /// with `GL_INVALID_OPERATION` as a whole (as Mesa refuses its list node).
    Arrays(PrimitiveMode, Vec<Command>),
    /// Any other compiled command.
    Call(Replay),
}

/// The list being compiled.
struct Compiling {
    id: u32,
    mode: ListMode,
    commands: Vec<Command>,
}

/// A context's display lists and the compile/replay bookkeeping.
#[derive(Default)]
pub struct DisplayLists {
    /// Finished lists by name.
    lists: BTreeMap<u32, Arc<[Command]>>,
    /// Names `glGenLists` reserved that no list has been compiled under yet,
    /// as runs (first → last): an entry per name had been 53 s and 7.6 GB
    /// for `glGenLists(100000000)`.
    reserved: BTreeMap<u32, u32>,
    compiling: Option<Compiling>,
    /// `glCallList` nesting now; nothing is recorded while a list runs.
    depth: u32,
    /// A colour or secondary colour command ran in the list being run (its
    /// vertices carry colour).
    color_seen: bool,
}

impl std::fmt::Debug for DisplayLists {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DisplayLists")
            .field("lists", &self.lists.len())
            .field("compiling", &self.compiling.as_ref().map(|c| (c.id, c.mode, c.commands.len())))
            .field("depth", &self.depth)
            .finish()
    }
}

impl DisplayLists {
    /// A call made now is to be recorded (a list is open and none is running).
    #[inline]
    pub fn recording(&self) -> bool {
        self.compiling.is_some() && self.depth == 0
    }

    /// Whether a colour command has run in the current (outermost) list call.
    pub fn color_seen(&self) -> bool {
        self.color_seen
    }

    /// Whether the open list also executes its commands.
    pub fn executing(&self) -> bool {
        self.compiling.as_ref().is_some_and(|c| c.mode == ListMode::CompileAndExecute)
    }

    /// Append a command to the open list; true when it is to run now as well
    /// (`GL_COMPILE_AND_EXECUTE`).
    pub fn record(&mut self, command: Command) -> bool {
        match &mut self.compiling {
            Some(c) => {
                c.commands.push(command);
                c.mode == ListMode::CompileAndExecute
            }
            None => true,
        }
    }

    /// `GL_LIST_INDEX` and `GL_LIST_MODE` (0 when no list is open).
    pub fn open_list(&self) -> Option<(u32, ListMode)> {
        self.compiling.as_ref().map(|c| (c.id, c.mode))
    }

    /// Start compiling `id`; false if a list is already open.
    pub fn open(&mut self, id: u32, mode: ListMode) -> bool {
        if self.compiling.is_some() {
            return false;
        }
        self.compiling = Some(Compiling { id, mode, commands: Vec::new() });
        true
    }

    /// Finish the open list (replacing any list of that name); false if none is open.
    pub fn close(&mut self) -> bool {
        match self.compiling.take() {
            Some(c) => {
                self.unreserve(c.id, c.id);
                self.lists.insert(c.id, c.commands.into());
                true
            }
            None => false,
        }
    }

    /// `glIsList`.
    pub fn exists(&self, id: u32) -> bool {
        self.lists.contains_key(&id) || self.reserved.range(..=id).next_back().is_some_and(|(_, &last)| last >= id)
    }

    /// `glGenLists`: reserve `range` consecutive unused names after the
    /// largest one in use (Mesa's choice); 0 when they would not fit.
    pub fn reserve(&mut self, range: u32) -> u32 {
        let Some(base) = self.free_block(range) else { return 0 };
        self.reserved.insert(base, base + (range - 1));
        base
    }

    /// The first of `range` consecutive unused names (none for 0): after the
    /// largest in use when they fit below 2³², else the first gap wide
    /// enough, as Mesa's `_mesa_HashFindFreeKeyBlock` (after a list named
    /// 0xFFFFFFFF the name after the largest had been that name again).
    fn free_block(&self, range: u32) -> Option<u32> {
        if range == 0 {
            return None;
        }
        let largest = self.lists.keys().next_back().copied().max(self.reserved.values().next_back().copied());
        let after_largest = largest.map_or(Some(1), |k| k.checked_add(1));
        if let Some(base) = after_largest.filter(|b| b.checked_add(range - 1).is_some()) {
            return Some(base);
        }
        let mut base = 1u32;
        for (first, last) in self.used_runs() {
            if first - base >= range {
                return Some(base);
            }
            base = last.checked_add(1)?;
        }
        base.checked_add(range - 1).map(|_| base)
    }

    /// The names in use as runs `(first, last)` in order: the lists' names
    /// and the reserved runs (which never overlap: a list compiled under a
    /// reserved name takes it out of its run).
    fn used_runs(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        let mut lists = self.lists.keys().map(|&k| (k, k)).peekable();
        let mut runs = self.reserved.iter().map(|(&first, &last)| (first, last)).peekable();
        std::iter::from_fn(move || match (lists.peek(), runs.peek()) {
            (Some(a), Some(b)) if a.0 < b.0 => lists.next(),
            (Some(_), None) => lists.next(),
            _ => runs.next(),
        })
    }

    /// Take the names `first..=last` out of the reserved runs.
    fn unreserve(&mut self, first: u32, last: u32) {
        let overlapping: Vec<(u32, u32)> = self
            .reserved
            .range(..=last)
            .rev()
            .take_while(|&(_, &end)| end >= first)
            .map(|(&start, &end)| (start, end))
            .collect();
        for (start, end) in overlapping {
            self.reserved.remove(&start);
            if start < first {
                self.reserved.insert(start, first - 1);
            }
            if end > last {
                self.reserved.insert(last + 1, end);
            }
        }
    }

    /// `glDeleteLists`.
    pub fn delete(&mut self, first: u32, range: u32) {
        if range == 0 {
            return;
        }
        let last = first.saturating_add(range - 1);
        let doomed: Vec<u32> = self.lists.range(first..=last).map(|(&k, _)| k).collect();
        for id in doomed {
            self.lists.remove(&id);
        }
        self.unreserve(first, last);
    }

    /// The commands of list `id`, if it exists and nesting allows one more level.
    fn enter(&mut self, id: u32) -> Option<Arc<[Command]>> {
        if self.depth >= MAX_LIST_NESTING {
            return None;
        }
        let list = self.lists.get(&id)?.clone();
        if self.depth == 0 {
            self.color_seen = false;
        }
        self.depth += 1;
        Some(list)
    }

    fn leave(&mut self) {
        self.depth -= 1;
    }
}

impl Context {
    /// Run list `id` (nothing if it does not exist or nesting is too deep).
    pub(crate) fn execute_list(&mut self, id: u32) {
        let Some(list) = self.lists.enter(id) else {
            return;
        };
        for command in list.iter() {
            self.replay(command);
        }
        self.lists.leave();
    }

    /// Run `f` as a list runs its commands: nothing it calls is recorded.
    pub(crate) fn unrecorded(&mut self, f: &dyn Fn(&mut Context)) {
        self.lists.depth += 1;
        f(self);
        self.lists.depth -= 1;
    }

    fn replay(&mut self, command: &Command) {
        use crate::gl::Gl;
        match command {
            Command::Begin(mode) => self.open_primitive(*mode, true),
            Command::End => self.end(),
            Command::Vertex(v) => self.vertex4(v[0], v[1], v[2], v[3]),
            Command::Normal(n) => self.normal3(n[0], n[1], n[2]),
            Command::Color(c) => {
                self.lists.color_seen = true;
                self.color4(c[0], c[1], c[2], c[3])
            }
            Command::TexCoord(u, t) => self.multi_tex_coord4(*u as usize, *t),
            Command::SecondaryColor([r, g, b]) => {
                self.lists.color_seen = true;
                self.secondary_color(*r, *g, *b)
            }
            Command::Arrays(mode, body) => {
                if self.outside_begin() {
                    self.open_primitive(*mode, true);
                    for command in body {
                        self.replay(command);
                    }
                    self.end();
                }
            }
            Command::Call(f) => f(self),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reserved_names_are_runs_split_by_lists_and_deletes() {
        let mut lists = DisplayLists::default();
        assert_eq!(lists.reserve(100_000_000), 1);
        assert!(lists.exists(1) && lists.exists(100_000_000) && !lists.exists(100_000_001));
        assert_eq!(lists.reserved.len(), 1);
        // A list compiled under a reserved name, then names deleted around it.
        assert!(lists.open(50, ListMode::Compile) && lists.close());
        lists.delete(40, 5);
        assert!(lists.exists(39) && !lists.exists(40) && !lists.exists(44) && lists.exists(45));
        assert!(lists.exists(50));
        assert_eq!(lists.reserve(2), 100_000_001);
        lists.delete(1, 200_000_000);
        assert!(!lists.exists(50) && !lists.exists(7) && lists.reserved.is_empty() && lists.lists.is_empty());
        assert_eq!(lists.reserve(3), 1);
    }

    #[test]
    fn near_the_last_name_the_first_gap_wide_enough() {
        let mut lists = DisplayLists::default();
        assert!(lists.open(u32::MAX, ListMode::Compile) && lists.close());
        assert_eq!(lists.reserve(10), 1);
        lists.delete(4, 3);
        // Names 1–3 and 7–10 reserved, 4–6 free, the list at u32::MAX.
        assert_eq!(lists.reserve(3), 4);
        assert_eq!(lists.reserve(5), 11);
        assert_eq!(lists.reserve(u32::MAX), 0);
    }
}
