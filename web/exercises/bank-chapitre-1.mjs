// @ts-check
// The exercises of chapter 1 (polar, cylindrical and spherical coordinates). Every number of a
// statement, an expected answer, a hint or a solution comes from the core; the parameters are
// drawn from the seed so that no case is degenerate (no point on an axis where the exercise is
// about quadrants, no cos/sin swap that gives the same point).
import { piForm, turnForm } from '../widgets/unites-angles.model.mjs';
import { rng } from './rng.mjs';
import { deg, degArg, factor, num, shownCanonical, tuple, txt, txtDeg, txtRad, txtTuple } from './tex.mjs';

/** @typedef {import('./engine.mjs').Generator} Generator */
/** @typedef {import('./engine.mjs').Core} Core */

const R = [1, 1.5, 2, 2.5, 3, 3.5, 4];
// angles whose cosine and sine differ in absolute value (no 45° + k·90°) and are not 0
const THETAS = [20, 30, 60, 70, 110, 120, 150, 160, 200, 210, 240, 250, 290, 300, 330, -20, -30, -60, -110, -120, -150, -160];

/** The pair (x, y) as the polaire-2d widget shows it: r ≥ 0 and θ in degrees. */
const polarState = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ rTheta) => {
  const [r, t] = core.canonicalPolar(rTheta[0], rTheta[1]);
  return { r, theta: core.degrees(t), unit: 'deg' };
};

/** The largest r the spheriques-jeu figure draws (its r field's maximum). */
const FIGURE_R = 3;

/**
 * Spherical coordinates drawn in 3D by the chapter's own figure, spheriques-jeu (the course's
 * frame, with the same point in the mathematicians' frame beside it). `of` takes [r, h, p] in
 * radians; an r beyond the figure's range is drawn at FIGURE_R, and the note says so.
 */
const directionView = (/** @type {Core} */ core) => ({
  widget: 'spheriques-jeu',
  of: (/** @type {ArrayLike<number>} */ rhp) => ({
    mode: 'spherique',
    r: Math.min(FIGURE_R, Math.round(rhp[0] * 10) / 10),
    h: Math.round(core.degrees(rhp[1])),
    p: Math.round(core.degrees(rhp[2])),
  }),
  note: `Chaque figure place le point au cap h et au tangage p donnés ; une distance r supérieure à ${FIGURE_R} y est ramenée à ${FIGURE_R} : comparez les directions.`,
});

/** @type {Generator} */
export const polaireEnCartesien = {
  id: 'polaire-en-cartesien',
  topic: 'polaire-vers-cartesien',
  chapter: 1,
  title: 'Des coordonnées polaires aux cartésiennes',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const r = g.pick(R);
    const t = g.pick(THETAS);
    const th = core.radians(t);
    const [x, y] = core.polarToCartesian(r, th);
    // cos and sin swapped: the point at 90° − θ
    const swapped = Array.from(core.polarToCartesian(r, core.radians(90 - t)));
    // θ read as radians by a calculator in radian mode
    const wrongUnit = core.polarToCartesian(r, t);
    return {
      statement: `Le point $P$ a pour coordonnées polaires $(r\\ ;\\ \\theta) = ${tuple([num(r), deg(t, 0)])}$. Donnez le couple $(x\\ ;\\ y)$ de ses coordonnées cartésiennes.`,
      expected: [x, y],
      options: { tol: 0.01 },
      format: '(x ; y), par exemple (1,25 ; −0,5)',
      answer: txtTuple([x, y]),
      hints: [
        'Tournez d’abord de θ depuis l’axe polaire, puis avancez de r : $x = r\\cos\\theta$ et $y = r\\sin\\theta$.',
        `Ici $\\cos ${degArg(t, 0)} = ${num(core.polarToCartesian(1, th)[0])}$.`,
      ],
      solution: `$x = r\\cos\\theta = ${num(r)} \\times ${factor(core.polarToCartesian(1, th)[0])} = ${num(x)}$ et $y = r\\sin\\theta = ${num(r)} \\times ${factor(core.polarToCartesian(1, th)[1])} = ${num(y)}$, donc $P = ${tuple([x, y])}$.`,
      mistakes: [
        { value: swapped, reason: 'cos-sin', message: 'Vous avez échangé le cosinus et le sinus : x = r cos θ, y = r sin θ.' },
        {
          value: Array.from(wrongUnit),
          reason: 'unite',
          message: 'Ces valeurs sont celles d’un angle lu en radians : θ est en degrés ici.',
        },
      ],
      compare: { widget: 'polaire-2d', of: (/** @type {number[]} */ v) => polarState(core, core.cartesianToPolar(v[0], v[1])) },
      checks: {
        accepted: [txtTuple([x, y], 3)],
        rejected: [txtTuple([x + 0.05, y]), txtTuple([x, -y])],
        mistakes: [
          { text: txtTuple(swapped), reason: 'cos-sin' },
          { text: txtTuple(Array.from(wrongUnit)), reason: 'unite' },
        ],
      },
    };
  },
};

/** @type {Generator} */
export const cartesienEnPolaire = {
  id: 'cartesien-en-polaire',
  topic: 'atan2',
  chapter: 1,
  title: 'Des coordonnées cartésiennes aux polaires canoniques',
  kind: 'polar',
  make(seed, core) {
    const g = rng(seed);
    let x = 0,
      y = 0;
    // x < 0 (where arctan(y/x) is wrong) three times out of four; never on an axis; r ≤ 4
    do {
      x = g.next() < 0.75 ? -g.int(1, 3) : g.int(1, 3);
      y = g.sign() * g.int(1, 3);
    } while (core.cartesianToPolar(x, y)[0] > 4);
    const [r, th] = core.cartesianToPolar(x, y);
    const thDeg = shownCanonical(core, core.degrees(th));
    const arctan = core.atan2(y / x, 1);
    const mistakes = [];
    if (x < 0)
      mistakes.push({
        value: [r, arctan],
        reason: 'quadrant',
        message: 'C’est arctan(y/x), qui ignore le quadrant : le point est à gauche de l’axe vertical, il faut atan2(y, x).',
      });
    return {
      statement: `Donnez la forme polaire canonique $(r\\ ;\\ \\theta)$ du point de coordonnées cartésiennes $(x\\ ;\\ y) = ${tuple([x, y], 0)}$, avec $r \\geq 0$ et $-180^\\circ < \\theta \\leq 180^\\circ$.`,
      expected: [r, th],
      options: { canonical: true, unit: 'deg', tol: 0.01 },
      format: '(r ; θ), θ en degrés, par exemple (2,5 ; −120°)',
      answer: txtTuple([r, txtDeg(thDeg)]),
      hints: [
        '$r = \\sqrt{x^2 + y^2}$, et l’angle est $\\operatorname{atan2}(y, x)$, pas $\\arctan(y/x)$.',
        `Le point est dans le quadrant où $x ${x < 0 ? '<' : '>'} 0$ et $y ${y < 0 ? '<' : '>'} 0$.`,
      ],
      solution: `$r = \\sqrt{(${num(x, 0)})^2 + (${num(y, 0)})^2} = ${num(r)}$ et $\\theta = \\operatorname{atan2}(${num(y, 0)}, ${num(x, 0)}) = ${deg(thDeg)}$${x < 0 ? `, alors que $\\arctan(y/x) = ${deg(core.degrees(arctan))}$ désignerait le point opposé` : ''}. Forme canonique : $${tuple([num(r), deg(thDeg)])}$.`,
      mistakes,
      compare: { widget: 'polaire-2d', of: (/** @type {number[]} */ v) => polarState(core, v) },
      checks: {
        accepted: [txtTuple([r, txtRad(th)]), txtTuple([r, txtDeg(shownCanonical(core, core.degrees(th), 1), 1)])],
        rejected: [txtTuple([r, txtDeg(core.degrees(th) + 5)]), txtTuple([r + 0.3, txtDeg(core.degrees(th))])],
        mistakes: [
          { text: txtTuple([-r, txtDeg(core.degrees(core.wrapPi(th + Math.PI)))]), reason: 'non-canonique' },
          ...mistakes.map((m) => ({ text: txtTuple([r, txtDeg(core.degrees(m.value[1]))]), reason: m.reason })),
        ],
      },
    };
  },
};

/** @type {Generator} */
export const canoniquePolaire = {
  id: 'canonique-polaire',
  topic: 'forme-canonique-polaire',
  chapter: 1,
  title: 'La forme polaire canonique',
  kind: 'polar',
  make(seed, core) {
    const g = rng(seed);
    const r = g.sign() * g.pick(R);
    // an angle outside (−180°, 180°] or a negative r: never already canonical
    let t = 0;
    do t = g.pick([10, 20, 30, 40, 50, 60, 70, 80, 100, 110, 120, 130, 140, 150, 160, 170]) * g.sign() + 360 * g.int(-2, 2);
    while (r > 0 && t > -180 && t <= 180);
    const [cr, ct] = core.canonicalPolar(r, core.radians(t));
    const ctDeg = shownCanonical(core, core.degrees(ct));
    const steps = [];
    if (r < 0)
      steps.push(
        `$r < 0$ : on prend $-r = ${num(-r)}$ et on ajoute $180^\\circ$ à $\\theta$, ce qui donne $${deg(core.degrees(core.polarAlias(r, core.radians(t), 1)[1]), 0)}$ ;`,
      );
    steps.push(
      `on ramène l’angle dans l’intervalle $-180^\\circ < \\theta \\leq 180^\\circ$ en ajoutant un multiple de $360^\\circ$ : $\\theta = ${deg(ctDeg)}$.`,
    );
    return {
      statement: `Donnez la forme canonique du couple de coordonnées polaires $(r\\ ;\\ \\theta) = ${tuple([num(r), deg(t, 0)])}$.`,
      expected: [cr, ct],
      options: { canonical: true, unit: 'deg', tol: 0.01 },
      format: '(r ; θ), θ en degrés',
      answer: txtTuple([cr, txtDeg(ctDeg)]),
      hints: [
        'Forme canonique : $r \\geq 0$ et $-180^\\circ < \\theta \\leq 180^\\circ$.',
        'Un $r$ négatif se corrige en changeant son signe et en ajoutant $180^\\circ$ à l’angle.',
      ],
      solution: `${steps.join(' ')} La forme canonique est $${tuple([num(cr), deg(ctDeg)])}$.`,
      mistakes:
        r < 0
          ? [
              {
                value: core.canonicalPolar(-r, core.radians(t)),
                reason: 'signe-r',
                message: 'Changer le signe de r ne suffit pas : il faut aussi ajouter 180° à l’angle.',
              },
            ]
          : [],
      compare: { widget: 'polaire-2d', of: (/** @type {number[]} */ v) => polarState(core, v) },
      checks: {
        accepted: [txtTuple([cr, txtRad(ct)])],
        rejected: [txtTuple([cr, txtDeg(ctDeg + 10)])],
        mistakes: [
          { text: txtTuple([r, txtDeg(t)]), reason: 'non-canonique' },
          ...(r < 0
            ? [{ text: txtTuple([-r, txtDeg(core.degrees(core.canonicalPolar(-r, core.radians(t))[1]))]), reason: 'signe-r' }]
            : []),
        ],
      },
    };
  },
};

/** @type {Generator} */
export const quadrantAtan2 = {
  id: 'quadrant-atan2',
  topic: 'atan2',
  chapter: 1,
  title: 'atan2 et les quadrants',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    let x = 0,
      y = 0;
    do {
      // half of the seeds on the left of the vertical axis; the axes themselves sometimes
      x = g.next() < 0.5 ? -g.int(0, 4) : g.int(0, 4);
      y = g.int(-4, 4);
    } while (x === 0 && y === 0);
    const a = core.atan2(y, x);
    const arctan = x !== 0 ? core.atan2(y / x, 1) : null;
    const mistakes =
      arctan !== null && x < 0
        ? [{ value: arctan, reason: 'quadrant', message: 'C’est arctan(y/x) : pour x < 0, atan2 ajoute ou retranche 180°.' }]
        : [];
    return {
      statement: `Calculez $\\operatorname{atan2}(y, x)$ pour $x = ${num(x, 0)}$ et $y = ${num(y, 0)}$, en degrés, avec un résultat $\\alpha$ tel que $-180^\\circ < \\alpha \\leq 180^\\circ$.`,
      expected: a,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle, par exemple −135° (un nombre seul est lu en degrés)',
      answer: txtDeg(core.degrees(a)),
      hints: [
        'atan2 regarde les signes de $x$ et de $y$ séparément : le point $(x\\ ;\\ y)$ dit le quadrant.',
        x === 0
          ? 'Sur l’axe vertical, l’angle est $\\pm 90^\\circ$ selon le signe de $y$.'
          : x < 0
            ? 'Pour $x < 0$, partez de $\\arctan(y/x)$ et corrigez de $180^\\circ$.'
            : 'Pour $x > 0$, atan2 et $\\arctan(y/x)$ coïncident.',
      ],
      solution: `Le point $${tuple([x, y], 0)}$ ${x === 0 ? 'est sur l’axe vertical' : y === 0 ? 'est sur l’axe horizontal' : `est dans le quadrant où $x ${x < 0 ? '<' : '>'} 0$, $y ${y < 0 ? '<' : '>'} 0$`}${arctan !== null ? ` ; $\\arctan(y/x) = ${deg(core.degrees(arctan))}$` : ''}. D’où $\\operatorname{atan2}(${num(y, 0)}, ${num(x, 0)}) = ${deg(core.degrees(a))}$.`,
      mistakes,
      checks: {
        accepted: [`${txt(a)} rad`, txtDeg(core.degrees(a), 1)],
        rejected: [txtDeg(core.degrees(a) + 2), txtDeg(core.degrees(a) + 360)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const cylindriqueEnCartesien = {
  id: 'cylindrique-en-cartesien',
  topic: 'cylindriques',
  chapter: 1,
  title: 'Des coordonnées cylindriques aux cartésiennes',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const r = g.pick(R);
    const t = g.pick(THETAS);
    const z = g.sign() * g.pick([0.5, 1, 1.5, 2, 3]);
    const v = core.cylindricalToCartesian(r, core.radians(t), z);
    const swapped = core.cylindricalToCartesian(r, core.radians(90 - t), z);
    return {
      statement: `Un point a pour coordonnées cylindriques $(r\\ ;\\ \\theta\\ ;\\ z) = ${tuple([num(r), deg(t, 0), num(z)])}$ (l’axe $z$ est l’axe du cylindre). Donnez le triplet $(x\\ ;\\ y\\ ;\\ z)$ de ses coordonnées cartésiennes.`,
      expected: Array.from(v),
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(v),
      hints: [
        'Les cylindriques sont les polaires du plan $xy$, plus la hauteur $z$, inchangée.',
        '$x = r\\cos\\theta$, $y = r\\sin\\theta$.',
      ],
      solution: `$x = ${num(r)}\\cos ${degArg(t, 0)} = ${num(v[0])}$, $y = ${num(r)}\\sin ${degArg(t, 0)} = ${num(v[1])}$ et $z = ${num(z)}$ : le point $${tuple(v)}$.`,
      mistakes: [{ value: Array.from(swapped), reason: 'cos-sin', message: 'Cosinus et sinus échangés : x = r cos θ et y = r sin θ.' }],
      checks: {
        accepted: [txtTuple(v, 3)],
        rejected: [txtTuple([v[0], v[1], -v[2]]), txtTuple([v[0] + 0.1, v[1], v[2]])],
        mistakes: [{ text: txtTuple(swapped), reason: 'cos-sin' }],
      },
    };
  },
};

/** @type {Generator} */
export const spheriqueEnCartesien = {
  id: 'spherique-en-cartesien',
  topic: 'spheriques-jeu',
  chapter: 1,
  title: 'Des coordonnées sphériques (cap, tangage) aux cartésiennes',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const r = g.pick([1, 2, 3, 4, 5]);
    const h = g.pick([30, 60, 120, 150, -30, -60, -120, -150, 20, -70]);
    const p = g.pick([30, 60, -30, -60, 20, -40]);
    const [hr, pr] = [core.radians(h), core.radians(p)];
    const v = core.sphericalHpToCartesian(r, hr, pr);
    const upward = [v[0], -v[1], v[2]];
    const view = directionView(core);
    const math = core.sphericalToCartesian(r, hr, pr);
    return {
      statement: `Dans le repère main gauche du cours ($y$ vers le haut), un point a pour coordonnées sphériques $(r\\ ;\\ h\\ ;\\ p) = ${tuple([num(r), deg(h, 0), deg(p, 0)])}$ : cap $h$, tangage $p$ (positif vers le bas). Donnez $(x\\ ;\\ y\\ ;\\ z)$.`,
      expected: Array.from(v),
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(v),
      hints: [
        '$x = r\\cos p\\sin h$, $y = -r\\sin p$, $z = r\\cos p\\cos h$.',
        `Un tangage positif regarde vers le bas : ici $y$ est ${p > 0 ? 'négatif' : 'positif'}.`,
      ],
      solution: `$x = ${num(r)}\\cos ${degArg(p, 0)}\\sin ${degArg(h, 0)} = ${num(v[0])}$, $y = -${num(r)}\\sin ${degArg(p, 0)} = ${num(v[1])}$, $z = ${num(r)}\\cos ${degArg(p, 0)}\\cos ${degArg(h, 0)} = ${num(v[2])}$.`,
      mistakes: [
        {
          value: upward,
          reason: 'signe-tangage',
          message: 'Le signe de y est faux : un tangage positif regarde vers le bas, y = −r sin p.',
        },
        {
          value: Array.from(math),
          reason: 'convention',
          message: 'C’est la convention des mathématiciens (z vers le haut, φ depuis le pôle), pas celle du cours.',
        },
      ],
      compare: {
        ...view,
        of: (/** @type {number[]} */ xyz) => view.of(core.cartesianToSphericalHp(xyz[0], xyz[1], xyz[2])),
      },
      checks: {
        accepted: [txtTuple(v, 3)],
        rejected: [txtTuple([v[0] + 0.1, v[1], v[2]]), txtTuple([v[2], v[1], v[0]])],
        mistakes: [
          { text: txtTuple(upward), reason: 'signe-tangage' },
          { text: txtTuple(math), reason: 'convention' },
        ],
      },
    };
  },
};

/** @type {Generator} */
export const cartesienEnSpherique = {
  id: 'cartesien-en-spherique',
  topic: 'alias-spheriques',
  chapter: 1,
  title: 'Des coordonnées cartésiennes aux sphériques canoniques',
  kind: 'spherical',
  make(seed, core) {
    const g = rng(seed);
    let v = [0, 0, 0];
    // never on the vertical axis (there h is 0 by convention: a case of its own)
    do v = [g.int(-3, 3), g.int(-3, 3), g.int(-3, 3)];
    while (v[0] === 0 && v[2] === 0);
    const [r, h, p] = core.cartesianToSphericalHp(v[0], v[1], v[2]);
    const hDeg = shownCanonical(core, core.degrees(h));
    // the two usual slips: p = arcsin(y/r) (the sign of the course's downward pitch), and
    // h = atan2(z, x) (the arguments of atan2 swapped); each named when it changes the answer
    const flippedPitch =
      v[1] !== 0
        ? {
            value: [r, h, -p],
            reason: 'signe-tangage',
            message: 'Le tangage est de signe contraire : un tangage positif regarde vers le bas, p = arcsin(−y/r).',
          }
        : null;
    const hSwapped = core.atan2(v[2], v[0]);
    const swapped =
      Math.abs(core.wrapPi(hSwapped - h)) > core.radians(1)
        ? {
            value: [r, hSwapped, p],
            reason: 'atan2-arguments',
            message: 'Les arguments d’atan2 sont échangés : le cap se mesure depuis l’axe z vers l’axe x, h = atan2(x, z).',
          }
        : null;
    return {
      statement: `Donnez, sous sa forme canonique, le triplet $(r\\ ;\\ h\\ ;\\ p)$ (cap et tangage en degrés) du point $(x\\ ;\\ y\\ ;\\ z) = ${tuple(v, 0)}$ du repère du cours ($y$ vers le haut, tangage positif vers le bas).`,
      expected: [r, h, p],
      options: { canonical: true, unit: 'deg', tol: 0.01 },
      format: '(r ; h ; p), angles en degrés',
      answer: txtTuple([r, txtDeg(hDeg), txtDeg(core.degrees(p))]),
      hints: [
        '$r = \\sqrt{x^2 + y^2 + z^2}$, $h = \\operatorname{atan2}(x, z)$, $p = \\operatorname{atan2}\\!\\left(-y,\\ \\sqrt{x^2 + z^2}\\right)$.',
        'Canonique : $-180^\\circ < h \\leq 180^\\circ$ et $-90^\\circ \\leq p \\leq 90^\\circ$.',
      ],
      solution: `$r = ${num(r)}$, $h = \\operatorname{atan2}(${num(v[0], 0)}, ${num(v[2], 0)}) = ${deg(hDeg)}$, $p = ${deg(core.degrees(p))}$ : $${tuple([num(r), deg(hDeg), deg(core.degrees(p))])}$.`,
      mistakes: [...(flippedPitch ? [flippedPitch] : []), ...(swapped ? [swapped] : [])],
      compare: directionView(core),
      checks: {
        accepted: [txtTuple([r, txtRad(h), txtRad(p)])],
        rejected: [txtTuple([r, txtDeg(hDeg + 5), txtDeg(core.degrees(p))])],
        mistakes: [
          {
            text: txtTuple(Array.from(core.sphericalHpAlias(r, h, p)).map((x, i) => (i ? txtDeg(core.degrees(x)) : x))),
            reason: 'non-canonique',
          },
          ...[flippedPitch, swapped].flatMap((m) =>
            m
              ? [
                  {
                    text: txtTuple([r, txtDeg(shownCanonical(core, core.degrees(m.value[1]))), txtDeg(core.degrees(m.value[2]))]),
                    reason: m.reason,
                  },
                ]
              : [],
          ),
        ],
      },
    };
  },
};

/** @type {Generator} */
export const latitudeLongitude = {
  id: 'latitude-longitude',
  topic: 'spheriques',
  chapter: 1,
  title: 'Latitude et longitude',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const theta = g.int(5, 175) * g.sign();
    let phi = 0;
    do phi = g.int(5, 175);
    while (phi === 90);
    const m = core.sphericalToCartesian(1, core.radians(theta), core.radians(phi));
    // latitude and longitude read by the core: the math frame (x, y, z up) seen as the
    // course's (y up): x_c = y, y_c = z, z_c = x, so h is the longitude and −p the latitude
    const [, lon, down] = core.cartesianToSphericalHp(m[1], m[2], m[0]);
    const latitude = -down;
    const askLat = g.next() < 0.5;
    const expected = askLat ? latitude : lon;
    const wrong = askLat ? core.radians(phi) : latitude;
    return {
      statement: `Un point de la sphère terrestre a pour coordonnées sphériques des mathématiciens $\\theta = ${deg(theta, 0)}$ (azimut, compté depuis le méridien origine vers l’est) et $\\varphi = ${deg(phi, 0)}$ (angle depuis le pôle Nord). Quelle est sa ${askLat ? 'latitude, en degrés (positive au nord)' : 'longitude, en degrés (positive à l’est)'}\u00a0?`,
      expected,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés, par exemple 48,85°',
      answer: txtDeg(core.degrees(expected)),
      hints: [
        'L’azimut joue le rôle de la longitude ; la latitude se compte depuis l’équateur, pas depuis le pôle.',
        'Latitude $= 90^\\circ - \\varphi$.',
      ],
      solution: `La longitude est l’azimut, $${deg(core.degrees(lon))}$ ; la latitude est $90^\\circ - \\varphi = ${deg(core.degrees(latitude))}$. La réponse est donc $${deg(core.degrees(expected))}$.`,
      mistakes: [
        {
          value: wrong,
          reason: 'inversion',
          message: askLat ? 'φ se compte depuis le pôle : la latitude est 90° − φ.' : 'C’est la latitude : la longitude est l’azimut θ.',
        },
      ],
      checks: {
        accepted: [`${txt(expected)} rad`],
        rejected: [txtDeg(core.degrees(expected) + 3)],
        mistakes: [{ text: txtDeg(core.degrees(wrong)), reason: 'inversion' }],
      },
    };
  },
};

/** @type {Generator} */
export const placerPoint = {
  id: 'placer-point',
  topic: 'polaire-2d',
  chapter: 1,
  title: 'Placer un point donné en polaires',
  kind: 'polar',
  make(seed, core) {
    const g = rng(seed);
    const r = g.pick([1, 1.5, 2, 2.5, 3, 3.5]) * (g.next() < 0.4 ? -1 : 1);
    const t = g.pick(THETAS) + (g.next() < 0.3 ? 360 : 0);
    const [cr, ct] = core.canonicalPolar(r, core.radians(t));
    const ctDeg = shownCanonical(core, core.degrees(ct));
    return {
      statement: `Placez sur la figure le point de coordonnées polaires $(r\\ ;\\ \\theta) = ${tuple([num(r), deg(t, 0)])}$, en le faisant glisser ou avec les réglages $r$ et $\\theta$, puis vérifiez.`,
      expected: [r, core.radians(t)],
      options: { canonical: false, unit: 'deg', tol: 0.05, tolRad: core.radians(1) },
      format: 'le point placé sur la figure (les réglages r et θ acceptent aussi une valeur tapée)',
      answer: txtTuple([cr, txtDeg(ctDeg)]),
      hints: [
        'D’abord tourner de θ depuis l’axe polaire, ensuite avancer de r.',
        r < 0
          ? 'Avec $r < 0$, on avance à reculons : le point est à l’opposé, à $\\theta + 180^\\circ$.'
          : 'Les réglages de la figure acceptent aussi une valeur tapée.',
      ],
      solution: `Le point $${tuple([num(r), deg(t, 0)])}$ est aussi $${tuple([num(cr), deg(ctDeg)])}$ (forme canonique) : à la distance $${num(cr)}$ du pôle, dans la direction $${deg(ctDeg)}$, soit $(x\\ ;\\ y) = ${tuple(core.polarToCartesian(r, core.radians(t)))}$.`,
      mistakes:
        r < 0
          ? [{ value: [-r, core.radians(t)], reason: 'signe-r', message: 'Avec r < 0, le point est à l’opposé : tournez de θ + 180°.' }]
          : [],
      interactive: {
        widget: 'polaire-2d',
        initial: { r: 1, theta: 0, unit: 'deg' },
        text: (/** @type {Record<string, number>} */ s) => txtTuple([s.r, txtDeg(s.theta, 1)]),
      },
      compare: { widget: 'polaire-2d', of: (/** @type {number[]} */ v) => polarState(core, v) },
      checks: {
        accepted: [txtTuple([cr, txtDeg(shownCanonical(core, core.degrees(ct), 1), 1)]), txtTuple([-cr, txtDeg(ctDeg + 180)])],
        rejected: [txtTuple([cr, txtDeg(ctDeg + 15)])],
        mistakes: r < 0 ? [{ text: txtTuple([-r, txtDeg(t)]), reason: 'signe-r' }] : [],
      },
    };
  },
};

// alias-polaires: the angle of the alias with the opposite r, θ brought into (−180°, 180°]
/** @type {Generator} */
export const aliasPolaire = {
  id: 'alias-polaire',
  topic: 'alias-polaires',
  chapter: 1,
  title: 'Un alias d’un point en polaires',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const r = g.pick(R);
    // due west (180°) and the axes included; an angle beyond a half-turn three times out of ten
    const base = g.pick([180, 150, 135, 120, 90, 60, 45, 30, 0, -30, -45, -60, -90, -120, -135, -150]);
    const t = base + (g.next() < 0.3 ? 360 * g.sign() : 0);
    const given = g.next() < 0.5 ? -r : r;
    const th = core.radians(t);
    // the alias k = 1 has the opposite r; the core brings its angle into (−180°, 180°]
    const [, a1] = core.polarAlias(given, th, 1);
    const expected = core.wrapPi(a1);
    const shown = shownCanonical(core, core.degrees(expected));
    const same = core.wrapPi(th);
    const xy = core.polarToCartesian(given, th);
    return {
      statement: `Le point $P$ a pour coordonnées polaires $(r\\ ;\\ \\theta) = ${tuple([num(given), deg(t, 0)])}$. On veut l’écrire avec $r = ${num(-given)}$ : quel angle $\\theta$ faut-il alors, avec $-180^\\circ < \\theta \\leq 180^\\circ$ ?`,
      expected,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle, par exemple −135° (un nombre seul est lu en degrés)',
      answer: txtDeg(shown),
      hints: [
        'Changer le signe de $r$, c’est reculer au lieu d’avancer : pour arriver au même point, il faut faire face à la direction opposée.',
        'Les alias de $(r\\ ;\\ \\theta)$ sont les couples $((-1)^k r\\ ;\\ \\theta + k \\cdot 180^\\circ)$ ; ici $k = 1$, puis un nombre entier de tours ramène l’angle dans l’intervalle demandé.',
      ],
      solution: `Avec $k = 1$, l’alias est $${tuple([num(-given), deg(core.degrees(a1), 0)])}$ : on tourne d’un demi-tour de plus et l’on ${given > 0 ? 'recule' : 'avance'} de $${num(r)}$. Dans l’intervalle $-180^\\circ < \\theta \\leq 180^\\circ$, l’angle est $${deg(shown)}$ : $P = ${tuple([num(-given), deg(shown)])}$, le même point $(x\\ ;\\ y) = ${tuple(xy)}$.`,
      mistakes: [
        {
          value: same,
          reason: 'signe-r',
          message:
            'Changer le signe de r sans changer l’angle donne le point symétrique par rapport au pôle : il faut aussi tourner de 180°.',
        },
      ],
      checks: {
        accepted: [`${txt(expected)} rad`, txtDeg(shown, 1)],
        rejected: [txtDeg(shown + 5), txtDeg(shown === 180 ? -170 : shown + 360)],
        mistakes: [{ text: txtDeg(shownCanonical(core, core.degrees(same))), reason: 'signe-r' }],
      },
    };
  },
};

// topic usages-polaires: the orbit camera (lesson 04, polaires-3d)
/** @type {Generator} */
export const cameraOrbite = {
  id: 'camera-orbite',
  topic: 'usages-polaires',
  chapter: 1,
  title: 'Où est la caméra orbitale ?',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    // never the origin: there T + d·u would be −C, a sign slip rather than the camera put in front
    let T = [0, 0, 0];
    do T = [g.int(-3, 3), g.int(0, 2), g.int(-3, 3)];
    while (T[0] === 0 && T[1] === 0 && T[2] === 0);
    const d = g.pick([2, 3, 4, 5, 6, 8]);
    const h = g.pick([30, 60, 120, 150, -30, -60, -120, -150, 20, -70, 110, -160]);
    const p = g.pick([10, 20, 30, 40, 50, 60]);
    const u = core.sphericalHpToCartesian(d, core.radians(h), core.radians(p));
    // the camera looks at T along u: it stands d behind its gaze (vector arithmetic on the core's u)
    const C = T.map((t, i) => t - u[i]);
    const ahead = T.map((t, i) => t + u[i]);
    const below = T.map((t, i) => t - (i === 1 ? -u[i] : u[i]));
    return {
      statement: `Dans le repère du cours (main gauche, $y$ vers le haut, $z$ vers l’avant), une caméra orbitale suit la cible $T = ${tuple(T, 0)}$ à la distance $d = ${num(d)}$. Elle regarde la cible avec le cap $h = ${deg(h, 0)}$ et le tangage $p = ${deg(p, 0)}$ (un tangage positif regarde vers le bas), c’est-à-dire dans la direction $\\mathbf{u}(h\\ ;\\ p) = (\\cos p \\sin h\\ ;\\ -\\sin p\\ ;\\ \\cos p \\cos h)$. Donnez la position $C = (x\\ ;\\ y\\ ;\\ z)$ de la caméra.`,
      expected: C,
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(C),
      hints: [
        'La caméra regarde $T$ : elle se tient à la distance $d$ en arrière de son regard, $C = T - d\\,\\mathbf{u}(h\\ ;\\ p)$.',
        'Son tangage est positif, elle regarde vers le bas : elle est donc au-dessus de la cible, $y_C > y_T$.',
      ],
      solution: `$d\\,\\mathbf{u} = (${num(d)}\\cos ${degArg(p, 0)}\\sin ${degArg(h, 0)}\\ ;\\ -${num(d)}\\sin ${degArg(p, 0)}\\ ;\\ ${num(d)}\\cos ${degArg(p, 0)}\\cos ${degArg(h, 0)}) = ${tuple(u)}$, donc $C = T - d\\,\\mathbf{u} = ${tuple(C)}$.`,
      mistakes: [
        {
          value: ahead,
          reason: 'devant',
          message:
            'C’est le point que la caméra regarderait à la distance d au-delà de T : elle se tient en arrière de son regard, C = T − d·u.',
        },
        {
          value: below,
          reason: 'signe-tangage',
          message: 'Le signe de y est faux : un tangage positif regarde vers le bas, donc la caméra est au-dessus de la cible.',
        },
      ],
      checks: {
        accepted: [txtTuple(C, 3)],
        rejected: [txtTuple([C[0] + 0.1, C[1], C[2]]), txtTuple([C[2], C[1], C[0]])],
        mistakes: [
          { text: txtTuple(ahead), reason: 'devant' },
          { text: txtTuple(below), reason: 'signe-tangage' },
        ],
      },
    };
  },
};

// ——— topic unites-angles: degrees and radians, fractions of a turn, arc length ———

/** Multiples of 15° up to a turn: each has an exact form kπ/m (unites-angles.model.mjs). */
const ANGLES_15 = Array.from({ length: 24 }, (_, i) => 15 * (i + 1));
/** Radians given as plain numbers (no π in them). */
const PLAIN_RADIANS = [0.5, 1, 1.5, 2, 2.5, 3, 4, 5];

/** `3π/4` (from piForm) in TeX: `\frac{3\pi}{4}`. */
const piTeX = (/** @type {string} */ form) => {
  const [top, bottom] = form.replace('π', '\\pi').split('/');
  return bottom ? `\\frac{${top}}{${bottom}}` : top;
};

/** @type {Generator} */
export const angleEnRadians = {
  id: 'angle-en-radians',
  topic: 'unites-angles',
  chapter: 1,
  title: 'Degrés, radians, tours et longueur d’arc',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    const variant = g.int(0, 3);
    if (variant === 0) return degreesToRadians(g.pick(ANGLES_15), core);
    if (variant === 1) return radiansToDegrees(g.next() < 0.7 ? { deg: g.pick(ANGLES_15) } : { rad: g.pick(PLAIN_RADIANS) }, core);
    if (variant === 2) return turnFraction(g.pick(ANGLES_15), g.next() < 0.5, core);
    return arcLength(g.pick([0.5, 1.5, 2, 2.5, 3, 4, 5]), g.pick([20, 40, 72, 100, 135, 150, 200, 250, 300]), core);
  },
};

/**
 * Degrees → radians: the answer as a multiple of π (`3π/4`) or a decimal; multiplying by 180/π
 * instead of π/180 is named.
 * @param {number} d
 * @param {Core} core
 */
function degreesToRadians(d, core) {
  const rad = core.radians(d);
  const form = /** @type {string} */ (piForm(d));
  const inverted = core.degrees(d);
  return {
    statement: `Convertissez l’angle $${deg(d, 0)}$ en radians.`,
    expected: rad,
    options: { tol: 1e-3 },
    format: 'un nombre de radians, sans unité\u00a0: un multiple de π (par exemple π/4) ou une valeur décimale (0,785)',
    answer: form,
    hints: [
      'Un demi-tour vaut à la fois $180^\\circ$ et $\\pi$ rad : $\\theta_{\\text{rad}} = \\theta_{\\text{deg}} \\times \\dfrac{\\pi}{180}$.',
      `Simplifiez la fraction $\\dfrac{${num(d, 0)}}{180}$.`,
    ],
    solution: `$${num(d, 0)} \\times \\dfrac{\\pi}{180} = ${piTeX(form)} \\approx ${num(rad)}$ rad.`,
    mistakes: [
      {
        value: inverted,
        reason: 'unite',
        message: 'Vous avez multiplié par 180/π : pour passer des degrés aux radians, on multiplie par π/180.',
      },
    ],
    checks: {
      accepted: [txt(rad, 4), txt(rad, 3)],
      rejected: [txt(rad + 0.01, 4), txt(d, 0)],
      mistakes: [{ text: txt(inverted, 4), reason: 'unite' }],
    },
  };
}

/**
 * Radians → degrees, the angle given as a multiple of π (`deg`) or as a plain number (`rad`).
 * @param {{ deg?: number, rad?: number }} given
 * @param {Core} core
 */
function radiansToDegrees(given, core) {
  const rad = given.rad ?? core.radians(/** @type {number} */ (given.deg));
  const d = core.degrees(rad);
  const shownRad = given.deg !== undefined ? piTeX(/** @type {string} */ (piForm(given.deg))) : num(rad);
  const inverted = core.radians(rad);
  return {
    statement: `Convertissez l’angle $${shownRad}$ rad en degrés.`,
    expected: d,
    options: { tol: 0.01 },
    format: 'un nombre de degrés, sans le symbole °, par exemple 135 ou 57,3',
    answer: txt(d, 2),
    hints: [
      '$\\pi$ rad valent $180^\\circ$ : $\\theta_{\\text{deg}} = \\theta_{\\text{rad}} \\times \\dfrac{180}{\\pi}$.',
      given.deg !== undefined ? 'Remplacez $\\pi$ par $180^\\circ$.' : 'Un radian vaut environ $57{,}3^\\circ$.',
    ],
    solution: `$${shownRad} \\times \\dfrac{180}{\\pi} = ${deg(d)}$.`,
    mistakes: [
      {
        value: inverted,
        reason: 'unite',
        message: 'Vous avez multiplié par π/180 : pour passer des radians aux degrés, on multiplie par 180/π.',
      },
    ],
    checks: {
      accepted: [txt(d, 4)],
      rejected: [txt(d + 0.5, 2), txt(rad, 4)],
      mistakes: [{ text: txt(inverted, 6), reason: 'unite' }],
    },
  };
}

/**
 * The fraction of a turn of an angle given in degrees or (`asPi`) as a multiple of π; reading
 * π as a whole turn (the fraction twice too large) is named.
 * @param {number} d
 * @param {boolean} asPi
 * @param {Core} core
 */
function turnFraction(d, asPi, core) {
  const turn = core.lerp(0, d, 1 / 360);
  const half = core.lerp(0, d, 1 / 180);
  const shown = asPi ? `$${piTeX(/** @type {string} */ (piForm(d)))}$ rad` : `$${deg(d, 0)}$`;
  return {
    statement: `Quelle fraction de tour représente un angle de ${shown}\u00a0?`,
    expected: turn,
    options: { tol: 1e-3 },
    format: 'une fraction ou un nombre décimal, par exemple 3/8 ou 0,375',
    answer: /** @type {string} */ (turnForm(d)),
    hints: [
      'Un tour complet vaut $360^\\circ$, soit $2\\pi$ rad.',
      asPi ? 'Divisez par $2\\pi$, pas par $\\pi$.' : 'Divisez par $360^\\circ$.',
    ],
    solution: `${asPi ? `$${piTeX(/** @type {string} */ (piForm(d)))} \\div 2\\pi$` : `$${num(d, 0)} \\div 360$`} $= ${num(turn)}$, soit $${piTeX(/** @type {string} */ (turnForm(d)))}$ de tour.`,
    mistakes: [
      {
        value: half,
        reason: 'demi-tour',
        message: 'Un tour complet vaut 360°, soit 2π rad : vous avez divisé par un demi-tour (180°, ou π rad).',
      },
    ],
    checks: {
      accepted: [txt(turn, 4)],
      rejected: [txt(turn + 0.01, 4)],
      mistakes: [{ text: txt(half, 4), reason: 'demi-tour' }],
    },
  };
}

/**
 * The arc of radius r intercepted by an angle given in degrees: s = r·θ with θ in radians,
 * computed by the core as lerp(0, θ, r); r·θ with θ in degrees is named.
 * @param {number} r
 * @param {number} d
 * @param {Core} core
 */
function arcLength(r, d, core) {
  const rad = core.radians(d);
  const s = core.lerp(0, rad, r);
  const wrong = core.lerp(0, d, r);
  return {
    statement: `Sur un cercle de rayon $r = ${num(r)}$ m, un angle au centre de $${deg(d, 0)}$ intercepte un arc. Quelle est la longueur $s$ de cet arc, en mètres\u00a0?`,
    expected: s,
    options: { tol: 0.01 },
    format: 'un nombre de mètres, par exemple 3,14',
    answer: txt(s, 3),
    hints: [
      '$s = r\\theta$, avec $\\theta$ en radians : c’est la définition même du radian.',
      `Convertissez d’abord : $${deg(d, 0)} = ${num(rad)}$ rad.`,
    ],
    solution: `$\\theta = ${deg(d, 0)} = ${num(rad)}$ rad, donc $s = r\\theta = ${num(r)} \\times ${num(rad)} = ${num(s, 3)}$ m.`,
    mistakes: [
      {
        value: wrong,
        reason: 'unite',
        message: 'La formule s = rθ demande θ en radians : vous avez multiplié r par un nombre de degrés.',
      },
    ],
    checks: {
      accepted: [txt(s, 4)],
      rejected: [txt(s + 0.1, 3)],
      mistakes: [{ text: txt(wrong, 3), reason: 'unite' }],
    },
  };
}

// ——— topic vecteurs-polaires (lesson 05, spheriques-jeu): a vector from its length and direction ———

// plane angles and headings with |cos| ≠ |sin| (a cos/sin swap never gives the same vector)
const VECTOR_ANGLES = [20, 30, 60, 70, 110, 120, 150, 160, -20, -30, -60, -70, -110, -120, -150, -160];

/** @type {Generator} */
export const vecteurPolaire = {
  id: 'vecteur-polaire',
  topic: 'vecteurs-polaires',
  chapter: 1,
  title: 'Les composantes d’un vecteur donné par sa longueur et sa direction',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const L = g.pick([1, 1.5, 2, 2.5, 3, 4, 5]);
    const space = g.next() < 0.6;
    if (!space) {
      const t = g.pick(VECTOR_ANGLES);
      const v = Array.from(core.polarToCartesian(L, core.radians(t)));
      const swapped = Array.from(core.polarToCartesian(L, core.radians(90 - t)));
      const u = core.polarToCartesian(1, core.radians(t));
      return {
        statement: `Dans le plan ($x$ vers la droite, $y$ vers le haut), un bateau avance à la vitesse $L = ${num(L)}$ m/s dans la direction qui fait l’angle $\\theta = ${deg(t, 0)}$ avec l’axe des $x$ (sens trigonométrique). Donnez les composantes $(v_x\\ ;\\ v_y)$ de sa vitesse.`,
        expected: v,
        options: { tol: 0.01 },
        format: '(x ; y), par exemple (1,25 ; −0,5)',
        answer: txtTuple(v),
        hints: [
          'Un vecteur se convertit comme un point : $v_x = L\\cos\\theta$ et $v_y = L\\sin\\theta$.',
          `Ici $\\cos ${degArg(t, 0)} = ${num(u[0])}$ et $\\sin ${degArg(t, 0)} = ${num(u[1])}$.`,
        ],
        solution: `$v_x = ${num(L)} \\times ${factor(u[0])} = ${num(v[0])}$ et $v_y = ${num(L)} \\times ${factor(u[1])} = ${num(v[1])}$ : la vitesse est $${tuple(v)}$ m/s.`,
        mistakes: [
          {
            value: swapped,
            reason: 'cos-sin',
            message: 'Cosinus et sinus échangés : la composante x vaut L cos θ, la composante y vaut L sin θ.',
          },
        ],
        checks: {
          accepted: [txtTuple(v, 3)],
          rejected: [txtTuple([v[0] + 0.05, v[1]]), txtTuple([v[0], -v[1]])],
          mistakes: [{ text: txtTuple(swapped), reason: 'cos-sin' }],
        },
      };
    }
    const h = g.pick(VECTOR_ANGLES);
    const p = g.pick([10, 20, 30, 60, -10, -20, -30, -60]);
    const [hr, pr] = [core.radians(h), core.radians(p)];
    const v = Array.from(core.sphericalHpToCartesian(L, hr, pr));
    const upward = [v[0], -v[1], v[2]];
    const swapped = [v[2], v[1], v[0]];
    const math = Array.from(core.sphericalToCartesian(L, hr, pr));
    const u = core.sphericalHpToCartesian(1, hr, pr);
    return {
      statement: `Un drone vole à la vitesse $L = ${num(L)}$ m/s, au cap $h = ${deg(h, 0)}$ et au tangage $p = ${deg(p, 0)}$ (${p < 0 ? 'il monte' : 'il descend'} : le tangage est positif vers le bas). Dans le repère main gauche du cours ($x$ vers la droite, $y$ vers le haut, $z$ vers l’avant), donnez les composantes $(v_x\\ ;\\ v_y\\ ;\\ v_z)$ de sa vitesse.`,
      expected: v,
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(v),
      hints: [
        'Un vecteur se convertit comme un point : $v_x = L\\cos p\\sin h$, $v_y = -L\\sin p$, $v_z = L\\cos p\\cos h$.',
        `Le drone ${p < 0 ? 'monte' : 'descend'} : $v_y$ est ${p < 0 ? 'positive' : 'négative'}.`,
      ],
      solution: `$v_x = ${num(L)}\\cos ${degArg(p, 0)}\\sin ${degArg(h, 0)} = ${num(v[0])}$, $v_y = -${num(L)}\\sin ${degArg(p, 0)} = ${num(v[1])}$, $v_z = ${num(L)}\\cos ${degArg(p, 0)}\\cos ${degArg(h, 0)} = ${num(v[2])}$ : la vitesse est $${tuple(v)}$ m/s, de longueur $${num(L)}$ et de direction $${tuple([num(u[0]), num(u[1]), num(u[2])])}$.`,
      mistakes: [
        {
          value: upward,
          reason: 'signe-tangage',
          message: 'Le signe de la composante verticale est faux : un tangage positif regarde vers le bas, y = −L sin p.',
        },
        {
          value: swapped,
          reason: 'cos-sin',
          message: 'Les composantes x et z sont échangées : le cap se mesure depuis l’axe z vers l’axe x, x = L cos p sin h.',
        },
        {
          value: math,
          reason: 'convention',
          message: 'C’est la formule des mathématiciens (z vers le haut, φ depuis le pôle), pas celle du cours.',
        },
      ],
      checks: {
        accepted: [txtTuple(v, 3)],
        rejected: [txtTuple([v[0] + 0.1, v[1], v[2]]), txtTuple([v[0], v[1], -v[2]])],
        mistakes: [
          { text: txtTuple(upward), reason: 'signe-tangage' },
          { text: txtTuple(swapped), reason: 'cos-sin' },
          { text: txtTuple(math), reason: 'convention' },
        ],
      },
    };
  },
};

/** The bank of chapter 1, in the order of the course. */
export const CHAPITRE_1 = [
  placerPoint,
  polaireEnCartesien,
  canoniquePolaire,
  quadrantAtan2,
  cartesienEnPolaire,
  latitudeLongitude,
  cylindriqueEnCartesien,
  spheriqueEnCartesien,
  cartesienEnSpherique,
  aliasPolaire,
  cameraOrbite,
  angleEnRadians,
  vecteurPolaire,
];
