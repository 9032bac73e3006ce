// @ts-check
// The other names of each lesson section, for the site's search (Pagefind): the English that
// tools and books use, and the French met elsewhere (LESSONS.md, « Terminology »). They are
// written into the section, hidden (`hidden`: neither shown nor read aloud), and indexed with a
// weight, so that `yaw` or `gimbal` finds the French section first. A section is named as the
// glossary names it, `<chapitre-N>/<lesson-slug>#<section-id>`; the glossary (web/glossary.mjs,
// `{ term, english, sections }`) adds its terms to the sections it lists through `sectionTerms`.

/** @typedef {{ en?: string[], fr?: string[] }} Terms */
/** @typedef {{ term: string, english?: string[], sections?: string[] }} GlossaryTerm */

/** @type {Record<string, Terms>} */
export const SEARCH_TERMS = {
  'chapitre-1/polaires-plan#polaire-2d': {
    en: ['polar coordinates', 'pole', 'polar axis', 'counterclockwise'],
    fr: ['repère polaire', 'angle polaire', 'sens trigonométrique', 'sens direct'],
  },
  'chapitre-1/polaires-plan#unites-angles': { en: ['degrees', 'radians', 'angle units'], fr: ['degré', 'radian'] },
  'chapitre-1/alias-polaires#alias-polaires': { en: ['polar aliasing'], fr: ['couples équivalents'] },
  'chapitre-1/alias-polaires#forme-canonique-polaire': { en: ['canonical polar coordinates'], fr: ['forme canonique polaire'] },
  'chapitre-1/cartesiennes-atan2#polaire-vers-cartesien': {
    en: ['polar to Cartesian', 'Cartesian coordinates'],
    fr: ['coordonnées cartésiennes'],
  },
  'chapitre-1/cartesiennes-atan2#atan2': { en: ['atan2', 'arctangent', 'two-argument arctangent'], fr: ['arc tangente'] },
  'chapitre-1/polaires-3d#usages-polaires': { en: ['orbit camera'], fr: ['caméra orbitale'] },
  'chapitre-1/polaires-3d#cylindriques': { en: ['cylindrical coordinates'], fr: ['coordonnées cylindriques'] },
  'chapitre-1/polaires-3d#spheriques': {
    en: ['spherical coordinates', 'azimuth', 'zenith angle', 'latitude', 'longitude'],
    fr: ['coordonnées sphériques', 'azimut', 'angle zénithal', 'colatitude'],
  },
  'chapitre-1/spheriques-jeu#spheriques-jeu': {
    en: ['heading', 'pitch', 'left-handed frame'],
    fr: ['assiette', 'repère main gauche', 'repère indirect'],
  },
  'chapitre-1/spheriques-jeu#alias-spheriques': { en: ['spherical aliasing'], fr: [] },
  'chapitre-1/spheriques-jeu#vecteurs-polaires': { en: ['vector length', 'magnitude'], fr: ['longueur d’un vecteur'] },
  'chapitre-2/orientation#orientation-direction': { en: ['orientation'], fr: [] },
  'chapitre-2/orientation#deplacement-angulaire': {
    en: ['angular displacement', 'upright space', 'object space', 'world space'],
    fr: ['orientation de référence'],
  },
  'chapitre-2/matrices#matrices': {
    en: ['rotation matrix', 'orthogonal matrix', 'transpose'],
    fr: ['matrice de rotation', 'matrice orthogonale'],
  },
  'chapitre-2/matrices#derive-matrices': {
    en: ['matrix creep', 'drift', 'orthonormalization', 'Gram–Schmidt'],
    fr: ['réorthonormalisation'],
  },
  'chapitre-2/angles-euler#euler-conventions': {
    en: ['Euler angles', 'bank', 'yaw', 'roll', 'heading-pitch-bank', 'intrinsic', 'extrinsic', 'Tait–Bryan angles'],
    fr: ['angles d’Euler', 'roulis', 'lacet', 'inclinaison', 'angles de Cardan'],
  },
  'chapitre-2/limites-euler#alias-euler': { en: ['aliasing'], fr: [] },
  'chapitre-2/blocage-cardan#blocage-cardan': {
    en: ['gimbal lock', 'gimbal', 'gimbals'],
    fr: ['blocage de cardan', 'anneaux de cardan'],
  },
  'chapitre-2/interpolation-euler#lerp': { en: ['lerp', 'linear interpolation'], fr: ['interpolation linéaire'] },
  'chapitre-2/interpolation-euler#interpolation-euler': { en: ['wrapPi'], fr: [] },
  'chapitre-2/quaternions#quaternion-axe-angle': {
    en: ['axis-angle'],
    fr: ['quaternion', 'axe et angle', 'demi-angle'],
  },
  'chapitre-2/quaternions#quaternion-negation-identite': {
    en: ['identity', 'double cover'],
    fr: ['identité', 'opposé'],
  },
  'chapitre-2/quaternions#quaternion-norme-conjugue': {
    en: ['norm', 'conjugate', 'inverse'],
    fr: ['conjugué', 'inverse'],
  },
  'chapitre-2/produit-quaternions#quaternion-produit': {
    en: ['Hamilton product', 'multiplication'],
    fr: ['multiplication'],
  },
  'chapitre-2/produit-quaternions#quaternion-rotation-vecteur': {
    en: ['rotate a vector', 'sandwich product'],
    fr: ['rotation d’un vecteur'],
  },
  'chapitre-2/difference-produit-scalaire#quaternion-difference': {
    en: ['relative rotation'],
    fr: ['rotation relative'],
  },
  'chapitre-2/difference-produit-scalaire#quaternion-produit-scalaire': { en: ['dot product'], fr: ['produit scalaire'] },
  'chapitre-2/log-exp-puissance#quaternion-log-exp-puissance': {
    en: ['logarithm', 'exponential', 'power'],
    fr: ['logarithme', 'exponentielle'],
  },
  'chapitre-2/slerp#slerp': {
    en: ['slerp', 'spherical linear interpolation'],
    fr: ['interpolation sphérique'],
  },
  'chapitre-2/nlerp#nlerp': { en: ['nlerp', 'normalized lerp'], fr: ['interpolation linéaire normalisée'] },
  'chapitre-2/avantages-comparaison#comparaison': { en: ['rotation representations'], fr: ['tableau comparatif'] },
  'chapitre-2/convertisseur#convertisseur': { en: ['rotation converter'], fr: ['convertisseur'] },
};

/**
 * The other names of one section (`chapitre-2/blocage-cardan#blocage-cardan`): its own, then
 * the English names of every glossary term whose first section it is,
 * each name once.
 * @param {string} key
 * @param {GlossaryTerm[]} [glossary]
 * @returns {{ en: string[], fr: string[] }}
 */
export function sectionTerms(key, glossary = []) {
  const own = SEARCH_TERMS[key] ?? {};
  // a term goes to the section that teaches it, the first it lists (the others only use it:
  // naming it there too would tie them with it)
  const listed = glossary.filter((t) => t.sections?.[0] === key);
  const once = (/** @type {string[]} */ xs) => [...new Set(xs)];
  return {
    en: once([...(own.en ?? []), ...listed.flatMap((t) => t.english ?? [])]),
    // (the French term is in the section's own text already: named again with weight 10, a term
    // like « logarithme de quaternion » put its section first for « quaternion »)
    fr: once(own.fr ?? []),
  };
}

/**
 * The hidden line that carries them in the page, in French (the excerpt of a result that
 * matched only there shows it): « Autres noms : lacet ; en anglais : yaw, heading. »; empty
 * when the section has none.
 * @param {{ en: string[], fr: string[] }} terms
 */
export function termsSentence({ en, fr }) {
  const parts = [];
  if (fr.length) parts.push(`Autres noms\u00a0: ${fr.join(', ')}`);
  if (en.length) parts.push(`en anglais\u00a0: ${en.join(', ')}`);
  return parts.length ? `${parts.join('\u00a0; ')}.` : '';
}
