// Every topic of the course, with a stable id. A lesson lists the topics it covers in its front
// matter; each topic has a section (a heading with that id) and a live widget of the same id.

/** @type {{ id: string, chapter: 1 | 2, title: string }[]} */
export const TOPICS = [
  { id: 'polaire-2d', chapter: 1, title: 'Coordonnées polaires en 2D' },
  { id: 'unites-angles', chapter: 1, title: 'Degrés et radians' },
  { id: 'alias-polaires', chapter: 1, title: 'Alias des coordonnées polaires' },
  { id: 'forme-canonique-polaire', chapter: 1, title: 'Forme canonique polaire' },
  { id: 'polaire-vers-cartesien', chapter: 1, title: 'Des polaires aux cartésiennes' },
  { id: 'atan2', chapter: 1, title: 'La fonction atan2' },
  { id: 'usages-polaires', chapter: 1, title: 'À quoi servent les coordonnées polaires' },
  { id: 'cylindriques', chapter: 1, title: 'Coordonnées cylindriques' },
  { id: 'spheriques', chapter: 1, title: 'Coordonnées sphériques' },
  { id: 'spheriques-jeu', chapter: 1, title: 'Coordonnées sphériques des jeux (cap et tangage)' },
  { id: 'alias-spheriques', chapter: 1, title: 'Alias et forme canonique sphériques' },
  { id: 'vecteurs-polaires', chapter: 1, title: 'Vecteurs en coordonnées polaires' },
  { id: 'orientation-direction', chapter: 2, title: 'Orientation et direction' },
  { id: 'deplacement-angulaire', chapter: 2, title: 'Orientation et déplacement angulaire' },
  { id: 'matrices', chapter: 2, title: 'Les matrices de rotation' },
  { id: 'derive-matrices', chapter: 2, title: 'Dérive numérique des matrices' },
  { id: 'euler-conventions', chapter: 2, title: 'Les angles d’Euler et leurs conventions' },
  { id: 'euler-avantages', chapter: 2, title: 'Avantages et limites des angles d’Euler' },
  { id: 'alias-euler', chapter: 2, title: 'Alias des angles d’Euler' },
  { id: 'blocage-cardan', chapter: 2, title: 'Le blocage de cardan' },
  { id: 'lerp', chapter: 2, title: 'Interpolation linéaire' },
  { id: 'interpolation-euler', chapter: 2, title: 'Interpoler des angles d’Euler' },
  { id: 'quaternion-axe-angle', chapter: 2, title: 'Quaternion, axe et angle' },
  { id: 'quaternion-negation-identite', chapter: 2, title: 'Négation et identité' },
  { id: 'quaternion-norme-conjugue', chapter: 2, title: 'Norme, conjugué et inverse' },
  { id: 'quaternion-produit', chapter: 2, title: 'Le produit de Hamilton' },
  { id: 'quaternion-rotation-vecteur', chapter: 2, title: 'Faire tourner un vecteur' },
  { id: 'quaternion-difference', chapter: 2, title: 'La «\u00a0différence\u00a0» d’une orientation à l’autre' },
  { id: 'quaternion-produit-scalaire', chapter: 2, title: 'Le produit scalaire' },
  { id: 'quaternion-log-exp-puissance', chapter: 2, title: 'Logarithme, exponentielle et puissance' },
  { id: 'slerp', chapter: 2, title: 'Slerp, l’interpolation sphérique' },
  { id: 'nlerp', chapter: 2, title: 'Nlerp, l’interpolation normalisée' },
  { id: 'quaternion-avantages', chapter: 2, title: 'Avantages et limites des quaternions' },
  { id: 'comparaison', chapter: 2, title: 'Comparaison des représentations' },
  { id: 'euler-vers-matrice', chapter: 2, title: 'Des angles d’Euler à la matrice' },
  { id: 'matrice-vers-euler', chapter: 2, title: 'De la matrice aux angles d’Euler' },
  { id: 'quaternion-vers-matrice', chapter: 2, title: 'Du quaternion à la matrice' },
  { id: 'matrice-vers-quaternion', chapter: 2, title: 'De la matrice au quaternion' },
  { id: 'euler-vers-quaternion', chapter: 2, title: 'Des angles d’Euler au quaternion' },
  { id: 'quaternion-vers-euler', chapter: 2, title: 'Du quaternion aux angles d’Euler' },
  { id: 'convertisseur', chapter: 2, title: 'Le convertisseur' },
];

export const TOPIC_IDS = TOPICS.map((t) => t.id);

export const CHAPTERS = [
  { number: 1, title: 'Coordonnées polaires' },
  { number: 2, title: 'Rotations et orientation en 3D' },
];

/**
 * The stages of the path through the course, as the home page shows it: a chapter's lessons
 * whose `order` lies in [from, to] form one stage, read in that order.
 */
export const PARTS = [
  {
    chapter: 1,
    from: 1,
    to: 3,
    title: 'Dans le plan',
    goal: 'repérer un point par une distance et un angle, et revenir aux coordonnées cartésiennes',
  },
  {
    chapter: 1,
    from: 4,
    to: 99,
    title: 'Dans l’espace',
    goal: 'les coordonnées cylindriques et sphériques, celles des jeux et leurs alias',
  },
  { chapter: 2, from: 1, to: 2, title: 'Décrire une orientation', goal: 'ce qu’est une orientation, et la matrice qui la porte' },
  {
    chapter: 2,
    from: 3,
    to: 8,
    title: 'Les angles d’Euler',
    goal: 'trois angles lisibles, leurs alias, le blocage de cardan et leur interpolation',
  },
  {
    chapter: 2,
    from: 9,
    to: 12,
    title: 'Les quaternions',
    goal: 'quatre nombres pour une rotation, leur produit, leur inverse, leur différence et leurs puissances',
  },
  { chapter: 2, from: 13, to: 15, title: 'Interpoler des orientations', goal: 'slerp et nlerp, de deux orientations à une animation' },
  { chapter: 2, from: 16, to: 99, title: 'Comparer et convertir', goal: 'choisir une représentation et passer de l’une à l’autre' },
];
