use splitter::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
struct Counting;
static N: AtomicUsize = AtomicUsize::new(0);
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        N.fetch_add(1, Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, s: usize) -> *mut u8 {
        N.fetch_add(1, Relaxed);
        unsafe { System.realloc(p, l, s) }
    }
}
#[global_allocator]
static A: Counting = Counting;
fn main() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for v in [20.0, 40.0] {
        let before = N.load(Relaxed);
        let mut f = Fracture::new(&pane, &model).unwrap();
        let mid = N.load(Relaxed);
        f.strike(&Strike::new(pane.center(), v, 1)).unwrap();
        let after = N.load(Relaxed);
        println!(
            "v {v}: new {} strike {} fragments {}",
            mid - before,
            after - mid,
            f.fragments().len()
        );
    }
}
