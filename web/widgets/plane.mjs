// A small plane whose orientation is obvious: the nose along +z (the course's forward), the
// wings along x, the fin up (+y), the right wing tip marked, in the course's left-handed frame.
// Shared by the 3D scene and the posters.

const S = 1.5;
const scale = (p) => p.map((v) => v * S);

export const PLANE = {
  /** Points of the outline, course frame. */
  nose: scale([0, 0, 1.1]),
  tail: scale([0, 0, -0.8]),
  wings: [
    [-1, 0, -0.15],
    [0, 0, 0.45],
    [1, 0, -0.15],
    [0, 0, -0.05],
  ].map(scale),
  fin: [
    [0, 0, -0.8],
    [0, 0.45, -0.85],
    [0, 0, -0.45],
  ].map(scale),
  rightWingTip: scale([1, 0, -0.15]),
};
