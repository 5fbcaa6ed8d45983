//! The master's C arrays, read and written one element at a time.
//!
//! A `(pointer, nvr)` pair is never turned into a slice: `nvr` comes from the caller and may
//! be anything (2^40 has been seen), so nothing is allocated or borrowed by its size. Element
//! `i` is touched only when the call gets to it, after every element before it was accepted,
//! so a call with a wrong `nvr` fails at the first bad value reference it reads.
use std::marker::PhantomData;

/// An input array of the master (`const T*` with `n` elements).
#[derive(Clone, Copy)]
pub struct In<'a, T> {
    p: *const T,
    n: usize,
    _life: PhantomData<&'a T>,
}

/// An output array of the master (`T*` with `n` elements).
pub struct Out<'a, T> {
    p: *mut T,
    n: usize,
    _life: PhantomData<&'a mut T>,
}

impl<'a, T: Copy> In<'a, T> {
    /// # Safety
    /// `p` must point to `n` readable elements when `n > 0` (the FMI contract); it is checked
    /// for NULL here.
    pub unsafe fn new(p: *const T, n: usize, what: &str) -> Result<Self, String> {
        if n > 0 && p.is_null() {
            return Err(format!("{what} is NULL"));
        }
        Ok(In {
            p,
            n,
            _life: PhantomData,
        })
    }

    pub fn from_slice(s: &'a [T]) -> Self {
        In {
            p: s.as_ptr(),
            n: s.len(),
            _life: PhantomData,
        }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Element `i < len()`.
    pub fn get(&self, i: usize) -> T {
        assert!(i < self.n, "array index {i} out of range {}", self.n);
        // SAFETY: `i < n` and the constructor's contract guarantees `n` readable elements.
        unsafe { self.p.add(i).read_unaligned() }
    }

    pub fn iter(&self) -> impl Iterator<Item = T> + '_ {
        (0..self.n).map(|i| self.get(i))
    }
}

impl<'a, T: Copy> Out<'a, T> {
    /// # Safety
    /// `p` must point to `n` writable elements when `n > 0` (the FMI contract); it is checked
    /// for NULL here.
    pub unsafe fn new(p: *mut T, n: usize, what: &str) -> Result<Self, String> {
        if n > 0 && p.is_null() {
            return Err(format!("{what} is NULL"));
        }
        Ok(Out {
            p,
            n,
            _life: PhantomData,
        })
    }

    pub fn from_slice(s: &'a mut [T]) -> Self {
        Out {
            p: s.as_mut_ptr(),
            n: s.len(),
            _life: PhantomData,
        }
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Writes element `i < len()`.
    pub fn set(&mut self, i: usize, v: T) {
        assert!(i < self.n, "array index {i} out of range {}", self.n);
        // SAFETY: `i < n` and the constructor's contract guarantees `n` writable elements.
        unsafe { self.p.add(i).write_unaligned(v) }
    }
}
