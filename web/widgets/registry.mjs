// @ts-check
// Every widget, one entry each: its id (the id of the topic and lesson section it serves), its
// model (shared by the build and the browser) and the loader of its 3D view (three.js, loaded
// only when the reader engages). A new widget is a model, a view and one line here.
import polaire2d from './polaire-2d.model.mjs';
import eulerConventions from './euler-conventions.model.mjs';
import slerp from './slerp.model.mjs';
import nlerp from './nlerp.model.mjs';
import aliasPolaires from './alias-polaires.model.mjs';
import formeCanoniquePolaire from './forme-canonique-polaire.model.mjs';
import usagesPolaires from './usages-polaires.model.mjs';
import cylindriques from './cylindriques.model.mjs';
import spheriques from './spheriques.model.mjs';
import unitesAngles from './unites-angles.model.mjs';
import spheriquesJeu from './spheriques-jeu.model.mjs';
import aliasSpheriques from './alias-spheriques.model.mjs';
import vecteursPolaires from './vecteurs-polaires.model.mjs';
import polaireVersCartesien from './polaire-vers-cartesien.model.mjs';
import atan2 from './atan2.model.mjs';
import matrices from './matrices.model.mjs';
import deriveMatrices from './derive-matrices.model.mjs';
import blocageCardan from './blocage-cardan.model.mjs';
import lerp from './lerp.model.mjs';
import interpolationEuler from './interpolation-euler.model.mjs';
import eulerAvantages from './euler-avantages.model.mjs';
import aliasEuler from './alias-euler.model.mjs';
import orientationDirection from './orientation-direction.model.mjs';
import deplacementAngulaire from './deplacement-angulaire.model.mjs';
import quaternionAxeAngle from './quaternion-axe-angle.model.mjs';
import quaternionNegationIdentite from './quaternion-negation-identite.model.mjs';
import quaternionNormeConjugue from './quaternion-norme-conjugue.model.mjs';
import quaternionProduit from './quaternion-produit.model.mjs';
import quaternionRotationVecteur from './quaternion-rotation-vecteur.model.mjs';
import quaternionLogExpPuissance from './quaternion-log-exp-puissance.model.mjs';
import eulerVersMatrice from './euler-vers-matrice.model.mjs';
import matriceVersEuler from './matrice-vers-euler.model.mjs';
import quaternionDifference from './quaternion-difference.model.mjs';
import quaternionProduitScalaire from './quaternion-produit-scalaire.model.mjs';
import quaternionVersMatrice from './quaternion-vers-matrice.model.mjs';
import matriceVersQuaternion from './matrice-vers-quaternion.model.mjs';
import eulerVersQuaternion from './euler-vers-quaternion.model.mjs';
import quaternionVersEuler from './quaternion-vers-euler.model.mjs';
import convertisseur from './convertisseur.model.mjs';
import quaternionAvantages from './quaternion-avantages.model.mjs';
import comparaison from './comparaison.model.mjs';

/** @type {import('./types').Entry[]} */
export const REGISTRY = [
  { id: 'polaire-2d', model: polaire2d, load: () => import('./polaire-2d') },
  { id: 'euler-conventions', model: eulerConventions, load: () => import('./euler-conventions') },
  { id: 'slerp', model: slerp, load: () => import('./slerp') },
  { id: 'alias-polaires', model: aliasPolaires, load: () => import('./alias-polaires') },
  { id: 'forme-canonique-polaire', model: formeCanoniquePolaire, load: () => import('./forme-canonique-polaire') },
  { id: 'usages-polaires', model: usagesPolaires, load: () => import('./usages-polaires') },
  { id: 'cylindriques', model: cylindriques, load: () => import('./cylindriques') },
  { id: 'spheriques', model: spheriques, load: () => import('./spheriques') },
  { id: 'unites-angles', model: unitesAngles, load: () => import('./unites-angles') },
  { id: 'spheriques-jeu', model: spheriquesJeu, load: () => import('./spheriques-jeu') },
  { id: 'alias-spheriques', model: aliasSpheriques, load: () => import('./alias-spheriques') },
  { id: 'vecteurs-polaires', model: vecteursPolaires, load: () => import('./vecteurs-polaires') },
  { id: 'polaire-vers-cartesien', model: polaireVersCartesien, load: () => import('./polaire-vers-cartesien') },
  { id: 'atan2', model: atan2, load: () => import('./atan2') },
  { id: 'matrices', model: matrices, load: () => import('./matrices') },
  { id: 'derive-matrices', model: deriveMatrices, load: () => import('./derive-matrices') },
  { id: 'blocage-cardan', model: blocageCardan, load: () => import('./blocage-cardan') },
  { id: 'lerp', model: lerp, load: () => import('./lerp') },
  { id: 'interpolation-euler', model: interpolationEuler, load: () => import('./interpolation-euler') },
  { id: 'euler-avantages', model: eulerAvantages, load: () => import('./euler-avantages') },
  { id: 'alias-euler', model: aliasEuler, load: () => import('./alias-euler') },
  { id: 'orientation-direction', model: orientationDirection, load: () => import('./orientation-direction') },
  { id: 'deplacement-angulaire', model: deplacementAngulaire, load: () => import('./deplacement-angulaire') },
  { id: 'quaternion-axe-angle', model: quaternionAxeAngle, load: () => import('./quaternion-axe-angle') },
  { id: 'quaternion-negation-identite', model: quaternionNegationIdentite, load: () => import('./quaternion-negation-identite') },
  { id: 'quaternion-norme-conjugue', model: quaternionNormeConjugue, load: () => import('./quaternion-norme-conjugue') },
  { id: 'quaternion-produit', model: quaternionProduit, load: () => import('./quaternion-produit') },
  { id: 'quaternion-rotation-vecteur', model: quaternionRotationVecteur, load: () => import('./quaternion-rotation-vecteur') },
  { id: 'quaternion-log-exp-puissance', model: quaternionLogExpPuissance, load: () => import('./quaternion-log-exp-puissance') },
  { id: 'nlerp', model: nlerp, load: () => import('./nlerp') },
  { id: 'euler-vers-matrice', model: eulerVersMatrice, load: () => import('./euler-vers-matrice') },
  { id: 'matrice-vers-euler', model: matriceVersEuler, load: () => import('./matrice-vers-euler') },
  { id: 'quaternion-difference', model: quaternionDifference, load: () => import('./quaternion-difference') },
  { id: 'quaternion-produit-scalaire', model: quaternionProduitScalaire, load: () => import('./quaternion-produit-scalaire') },
  { id: 'quaternion-vers-matrice', model: quaternionVersMatrice, load: () => import('./quaternion-vers-matrice') },
  { id: 'matrice-vers-quaternion', model: matriceVersQuaternion, load: () => import('./matrice-vers-quaternion') },
  { id: 'euler-vers-quaternion', model: eulerVersQuaternion, load: () => import('./euler-vers-quaternion') },
  { id: 'quaternion-vers-euler', model: quaternionVersEuler, load: () => import('./quaternion-vers-euler') },
  { id: 'convertisseur', model: convertisseur, load: () => import('./convertisseur') },
  { id: 'quaternion-avantages', model: quaternionAvantages, load: () => import('./quaternion-avantages') },
  { id: 'comparaison', model: comparaison, load: () => import('./comparaison') },
];

/** The entry of a widget id, or undefined. */
export const entry = (/** @type {string} */ id) => REGISTRY.find((e) => e.id === id);
