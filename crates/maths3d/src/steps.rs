//! The canonicalization algorithms as lists of steps, so that a widget can replay them one by
//! one: each step names the rule of the course's algorithm, says whether its condition held,
//! and gives the state after it.

/// A rule of one of the course's canonicalization algorithms.
///
/// `turns` counts whole turns added to an angle (negative when turns are subtracted): the
/// course's "add 360° until θ > −180°" written once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// r = 0 ⇒ every angle ← 0.
    ZeroRadius,
    /// r < 0 ⇒ r ← −r, and the direction is reversed (polar: θ += 180°; spherical: h += 180°,
    /// p ← −p).
    NegativeRadius,
    /// The polar angle θ is brought into (−180°, 180°].
    WrapTheta { turns: i64 },
    /// The pitch is brought into [−90°, 270°) (spherical) or (−180°, 180°] (Euler).
    WrapPitch { turns: i64 },
    /// p > 90° (or p < −90° for Euler): h += 180°, p ← ±180° − p (and b += 180° for Euler).
    PitchBeyondVertical,
    /// |p| = 90° (spherical): h ← 0.
    PoleHeadingZero,
    /// |p| = 90° (Euler, gimbal lock): bank merged into heading (h ← h − b when p = +90°,
    /// h ← h + b when p = −90°), then b ← 0.
    GimbalMergeBank,
    /// The bank is brought into (−180°, 180°].
    WrapBank { turns: i64 },
    /// The heading is brought into (−180°, 180°].
    WrapHeading { turns: i64 },
}

impl Rule {
    /// A stable integer code for the rule, used across the wasm boundary.
    ///
    /// ```
    /// use maths3d::steps::Rule;
    /// assert_eq!(Rule::GimbalMergeBank.code(), 7);
    /// ```
    pub fn code(self) -> u8 {
        match self {
            Rule::ZeroRadius => 1,
            Rule::NegativeRadius => 2,
            Rule::WrapTheta { .. } => 3,
            Rule::WrapPitch { .. } => 4,
            Rule::PitchBeyondVertical => 5,
            Rule::PoleHeadingZero => 6,
            Rule::GimbalMergeBank => 7,
            Rule::WrapBank { .. } => 8,
            Rule::WrapHeading { .. } => 9,
        }
    }

    /// The turns added by a wrapping rule, 0 for the others.
    ///
    /// ```
    /// use maths3d::steps::Rule;
    /// assert_eq!(Rule::WrapHeading { turns: -2 }.turns(), -2);
    /// assert_eq!(Rule::ZeroRadius.turns(), 0);
    /// ```
    pub fn turns(self) -> i64 {
        match self {
            Rule::WrapTheta { turns }
            | Rule::WrapPitch { turns }
            | Rule::WrapBank { turns }
            | Rule::WrapHeading { turns } => turns,
            _ => 0,
        }
    }
}

/// One step of an algorithm: the rule, whether its condition held (if not, the state is
/// unchanged), and the state after it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step<T> {
    pub rule: Rule,
    pub applied: bool,
    pub state: T,
}

/// Collects the steps of an algorithm as it runs.
pub(crate) struct Trace<T> {
    pub steps: Vec<Step<T>>,
}

impl<T: Copy> Trace<T> {
    pub fn new() -> Self {
        Trace { steps: Vec::new() }
    }

    pub fn push(&mut self, rule: Rule, applied: bool, state: T) {
        self.steps.push(Step {
            rule,
            applied,
            state,
        });
    }
}
