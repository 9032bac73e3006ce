//! A size-class allocator for the wasm binary: blocks are powers of two, freed blocks go on a
//! free list per size and are reused as they are; small blocks are carved from 64 KiB pages,
//! large ones get pages of their own. The widgets allocate the same few sizes frame after
//! frame, which this serves perfectly, in a few hundred bytes of code where dlmalloc weighs
//! about 10 KB.
#![cfg(target_arch = "wasm32")]

use core::alloc::{GlobalAlloc, Layout};
use core::arch::wasm32::memory_grow;
use core::cell::UnsafeCell;
use core::ptr::null_mut;

const PAGE: usize = 65536;
const MIN_CLASS: u32 = 4; // 16 bytes: room for the free-list link, enough alignment for f64

struct State {
    free: [*mut u8; usize::BITS as usize],
    bump: usize,
    end: usize,
}

pub struct SizeClasses(UnsafeCell<State>);

// SAFETY: wasm32-unknown-unknown without the atomics feature runs on a single thread.
unsafe impl Sync for SizeClasses {}

impl SizeClasses {
    pub const fn new() -> Self {
        SizeClasses(UnsafeCell::new(State {
            free: [null_mut(); usize::BITS as usize],
            bump: 0,
            end: 0,
        }))
    }
}

/// The size class of a layout: log2 of the block size.
fn class(layout: Layout) -> u32 {
    let size = layout.size().max(layout.align()).max(1 << MIN_CLASS);
    size.next_power_of_two().trailing_zeros()
}

/// `pages` fresh pages of memory, or null.
fn grow(pages: usize) -> *mut u8 {
    let previous = memory_grow(0, pages);
    if previous == usize::MAX {
        null_mut()
    } else {
        (previous * PAGE) as *mut u8
    }
}

unsafe impl GlobalAlloc for SizeClasses {
    #[inline(never)]
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: single-threaded (see `Sync` above) and not reentrant: no other reference to
        // the state is alive while this one is.
        let s = unsafe { &mut *self.0.get() };
        let k = class(layout);
        // a block of 2³² bytes or more cannot be had (and would overflow the size below)
        let Some(slot) = s.free.get_mut(k as usize) else {
            return null_mut();
        };
        let head = *slot;
        if !head.is_null() {
            // SAFETY: a freed block of this class starts with the link to the next one.
            *slot = unsafe { *(head as *mut *mut u8) };
            return head;
        }
        let size = 1usize << k;
        if size >= PAGE {
            return grow(size / PAGE);
        }
        // blocks are aligned to their own size, which covers any alignment up to it
        let start = (s.bump + size - 1) & !(size - 1);
        if s.end == 0 || start + size > s.end {
            let page = grow(1);
            if page.is_null() {
                return null_mut();
            }
            s.bump = page as usize;
            s.end = s.bump + PAGE;
            // SAFETY: same layout, which the caller guaranteed valid.
            return unsafe { self.alloc(layout) };
        }
        s.bump = start + size;
        start as *mut u8
    }

    #[inline(never)]
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as in `alloc`.
        let s = unsafe { &mut *self.0.get() };
        if let Some(slot) = s.free.get_mut(class(layout) as usize) {
            // SAFETY: `ptr` is a block of this class (at least 16 bytes, aligned), given back
            // by its owner: its first word becomes the free-list link.
            unsafe { *(ptr as *mut *mut u8) = *slot };
            *slot = ptr;
        }
    }

    #[inline(never)]
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller guarantees that `new_size`, rounded up to `layout.align()`, fits.
        let new_layout = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        if class(new_layout) == class(layout) {
            return ptr;
        }
        // SAFETY: `new_layout` is valid (above); `ptr` was allocated with `layout`, and the two
        // blocks are distinct, each at least `min(old, new)` bytes long.
        unsafe {
            let new = self.alloc(new_layout);
            if !new.is_null() {
                core::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size));
                self.dealloc(ptr, layout);
            }
            new
        }
    }
}

#[global_allocator]
static ALLOCATOR: SizeClasses = SizeClasses::new();
