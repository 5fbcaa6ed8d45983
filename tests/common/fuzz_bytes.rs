//! The fuzz interpreters' reader of the fuzzer's bytes (`fmi_script.rs` for FMI 2.0,
//! `fmi3_script.rs` for FMI 3.0 read them the same way): numbers worth trying, values drawn
//! from a variable's own table row, step sizes.
/// Numbers worth trying: boundaries of the ranges the models check, and the exact values
/// of the issue-6 findings.
pub const INTERESTING: [f64; 24] = [
    0.0,
    1.0,
    -1.0,
    0.5,
    1e-3,
    1e-4,
    1e-6,
    14.0,
    2.0,
    1e-308,
    5e-324,
    1e308,
    -1e308,
    1e30,
    1e15,
    1e300,
    1e16,
    1.7e9,
    2147483647.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    151.84,
    5e8,
];

pub struct Bytes<'a> {
    pub data: &'a [u8],
    pub pos: usize,
}

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    pub fn done(&self) -> bool {
        self.pos >= self.data.len()
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    pub fn f64(&mut self) -> f64 {
        match self.u8() % 4 {
            0 | 1 => INTERESTING[self.u8() as usize % INTERESTING.len()],
            2 => (self.u8() as f64 - 128.0) * 10f64.powi(self.u8() as i32 % 20 - 10),
            _ => f64::from_le_bytes(std::array::from_fn(|_| self.u8())),
        }
    }
    /// A value for variable `v`, drawn from its own table row (the modelDescription's start,
    /// min and max): the start, a bound, the next number beyond a bound, the start scaled by a
    /// power of ten, or any number.
    pub fn value_for(&mut self, v: &gearfmu::models::Variable) -> f64 {
        let start = v.start.unwrap_or(0.0);
        let (lo, hi) = v.bounds().unwrap_or((f64::MIN, f64::MAX));
        match self.u8() % 8 {
            0 => start,
            1 => lo,
            2 => hi,
            3 => next_beyond(lo, -1.0),
            4 => next_beyond(hi, 1.0),
            5 => start * 10f64.powi(self.u8() as i32 % 41 - 20),
            6 => lo + (hi - lo) * (self.u8() as f64 / 255.0),
            _ => self.f64(),
        }
    }
    /// A row of a table of `n` rows: one byte, and for a table longer than 255 rows the byte
    /// 255 followed by two more picking a row from 255 on (so the rows beyond the first 255
    /// of PlanetaryStage and Drivetrain, their mesh losses among them, are reached; a table
    /// of at most 255 rows reads one byte as before).
    pub fn row(&mut self, n: usize) -> usize {
        let r = self.u8() as usize;
        if r == 255 && n > 255 {
            255 + (self.u8() as usize | (self.u8() as usize) << 8) % (n - 255)
        } else {
            r % n
        }
    }
    /// A step size: mostly short, sometimes anything.
    pub fn step(&mut self) -> f64 {
        match self.u8() % 8 {
            0 => self.f64(),
            k => 10f64.powi(-(k as i32) - 1),
        }
    }
    /// A count: mostly `n`, sometimes one more or less, or 0.
    pub fn len(&mut self, n: usize) -> usize {
        match self.u8() {
            0..=223 => n,
            224..=235 => n + 1,
            236..=247 => n.saturating_sub(1),
            _ => 0,
        }
    }
}

/// The next double after `x` in the direction of `dir` (-1 or +1).
pub fn next_beyond(x: f64, dir: f64) -> f64 {
    if !x.is_finite() {
        return x;
    }
    let up = (x > 0.0) == (dir > 0.0) || x == 0.0 && dir > 0.0;
    let bits = x.to_bits();
    if x == 0.0 {
        return if dir > 0.0 { 5e-324 } else { -5e-324 };
    }
    f64::from_bits(if up { bits + 1 } else { bits - 1 })
}
