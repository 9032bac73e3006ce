// @ts-check
// The course's glossary: every notion, its French definition, the English names the tools use,
// its notation (TeX; the definition may hold inline math too, `$…$`) and the sections that teach it (`<lesson-slug>#<section-id>`). Plain data:
// the glossary page renders it (web/pages/glossaire/), the lessons link their first use of each
// term to it (web/markdown/glossary-links.mjs), the search index reads its English names.
// `forms` are the French spellings matched in the lessons' prose (whole words, the first letter
// in either case): plural and variants, never a word so common it would link the wrong sense
// (« inverse », « différence », « opposé » are left out for that reason); `not` lists phrases
// that hold a form in another sense, never linked (« degrés de liberté »).

/**
 * @typedef {{
 *   id: string,
 *   term: string,
 *   forms: string[],
 *   not?: string[],
 *   english: string[],
 *   definition: string,
 *   notation?: string,
 *   sections: string[],
 * }} GlossaryTerm
 */

/** @type {GlossaryTerm[]} */
const TERMS = [
  {
    id: 'alias',
    term: 'alias',
    forms: ['alias'],
    english: ['alias', 'aliasing'],
    definition:
      'Une autre écriture du même point ou de la même orientation\u00a0: (−5\u00a0; −720°) et (5\u00a0; 180°) désignent le même point du plan. Coordonnées polaires, sphériques et angles d’Euler en ont une infinité\u00a0; un quaternion unitaire en a exactement deux, $\\mathbf{q}$ et $-\\mathbf{q}$.',
    sections: [
      'chapitre-1/alias-polaires#alias-polaires',
      'chapitre-1/spheriques-jeu#alias-spheriques',
      'chapitre-2/limites-euler#alias-euler',
      'chapitre-2/quaternions#quaternion-negation-identite',
    ],
  },
  {
    id: 'angle-canonique',
    term: 'angle canonique',
    forms: ['angle canonique', 'angles canoniques'],
    english: ['wrapped angle', 'principal angle'],
    definition:
      'Le représentant d’un angle dans l’intervalle $]{-180°}\\ ;\\ 180°]$, obtenu en retranchant un nombre entier de tours\u00a0; c’est ce que rend wrapPi. Plein ouest s’écrit 180°, jamais −180°.',
    notation: '\\operatorname{wrapPi}(\\theta) \\in\\ ]{-\\pi}\\ ;\\ \\pi]',
    sections: ['chapitre-1/alias-polaires#forme-canonique-polaire', 'chapitre-2/interpolation-euler#interpolation-euler'],
  },
  {
    id: 'angle-zenithal',
    term: 'angle zénithal',
    forms: ['angle zénithal', 'angles zénithaux'],
    english: ['zenith angle', 'polar angle', 'inclination'],
    definition:
      'En coordonnées sphériques (convention mathématique, z vers le haut), l’angle entre l’axe z et le point, de 0° au pôle Nord à 180° au pôle Sud. La latitude vaut 90° moins l’angle zénithal.',
    notation: '\\varphi \\in [0 ; \\pi]',
    sections: ['chapitre-1/polaires-3d#spheriques'],
  },
  {
    id: 'angles-cardan',
    term: 'angles de Cardan',
    forms: ['angles de Cardan', 'angle de Cardan'],
    english: ['Tait–Bryan angles', 'Cardan angles', 'nautical angles'],
    definition:
      'Trois angles d’Euler pris autour de trois axes différents, comme le cap, le tangage et le roulis du cours (y, puis x, puis z). On dit aussi angles de Tait–Bryan\u00a0; le cours, comme la plupart des logiciels, les appelle simplement angles d’Euler.',
    notation: '(h\\ ;\\ p\\ ;\\ b)',
    sections: ['chapitre-2/angles-euler#euler-conventions', 'chapitre-2/blocage-cardan#blocage-cardan'],
  },
  {
    id: 'angles-euler',
    term: 'angles d’Euler',
    forms: ['angles d’Euler', 'angle d’Euler'],
    english: ['Euler angles'],
    definition:
      'Trois angles qui décrivent une orientation par trois rotations successives autour d’axes donnés, dans un ordre donné. Dans le cours\u00a0: le cap h, le tangage p et le roulis b, appliqués dans cet ordre, de l’orientation de référence vers l’objet. Ils ne se lisent qu’avec leur convention\u00a0: axes, ordre, axes fixes ou mobiles, main du repère, unité.',
    notation: '(h\\ ;\\ p\\ ;\\ b)',
    sections: [
      'chapitre-2/angles-euler#euler-conventions',
      'chapitre-2/limites-euler#euler-avantages',
      'chapitre-2/limites-euler#alias-euler',
      'chapitre-2/convertisseur#convertisseur',
    ],
  },
  {
    id: 'angles-euler-propres',
    term: 'angles d’Euler propres',
    forms: ['angles d’Euler propres'],
    english: ['proper Euler angles', 'classic Euler angles'],
    definition:
      'Trois angles dont la première et la dernière rotation se font autour du même axe, comme z-x-z\u00a0: la précession, la nutation et la rotation propre de la mécanique du solide. Le cours ne s’en sert pas\u00a0; ses angles sont des angles de Cardan.',
    notation: '(\\psi\\ ;\\ \\theta\\ ;\\ \\phi)',
    sections: ['chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'atan2',
    term: 'atan2',
    forms: ['atan2'],
    english: ['atan2', 'two-argument arctangent'],
    definition:
      'L’arc tangente à deux arguments\u00a0: $\\operatorname{atan2}(y, x)$ donne l’angle polaire du point $(x\\ ;\\ y)$, dans $]{-180°}\\ ;\\ 180°]$, en tenant compte du quadrant que $\\arctan(y/x)$ confond. L’ordonnée s’écrit d’abord\u00a0; par convention du cours, $\\operatorname{atan2}(0, 0) = 0$.',
    notation: '\\theta = \\operatorname{atan2}(y, x)',
    sections: ['chapitre-1/cartesiennes-atan2#atan2', 'chapitre-1/cartesiennes-atan2#polaire-vers-cartesien'],
  },
  {
    id: 'axe-angle',
    term: 'axe-angle',
    forms: ['axe-angle'],
    english: ['axis-angle', 'axis–angle representation'],
    definition:
      'L’écriture d’une rotation par un axe unitaire et un angle autour de cet axe. Toute rotation en a une (théorème de rotation d’Euler)\u00a0; le quaternion en est la forme calculable, avec le demi-angle.',
    notation: '(\\hat{\\mathbf{n}}, \\theta)',
    sections: ['chapitre-2/quaternions#quaternion-axe-angle', 'chapitre-2/orientation#deplacement-angulaire'],
  },
  {
    id: 'axe-polaire',
    term: 'axe polaire',
    forms: ['axe polaire'],
    english: ['polar axis'],
    definition:
      'La demi-droite issue du pôle à partir de laquelle on mesure l’angle polaire\u00a0: dans le plan usuel, l’axe des x positifs.',
    sections: ['chapitre-1/polaires-plan#polaire-2d'],
  },
  {
    id: 'azimut',
    term: 'azimut',
    forms: ['azimut', 'azimuts'],
    english: ['azimuth'],
    definition:
      'En coordonnées sphériques et cylindriques, l’angle de la projection du point dans le plan horizontal, mesuré depuis l’axe polaire, l’axe des $x$. Il joue le rôle de la longitude.',
    notation: '\\theta',
    sections: ['chapitre-1/polaires-3d#spheriques', 'chapitre-1/polaires-3d#cylindriques'],
  },
  {
    id: 'blocage-cardan',
    term: 'blocage de cardan',
    forms: ['blocage de cardan', 'blocage de Cardan'],
    english: ['gimbal lock'],
    definition:
      'La perte d’un degré de liberté des angles d’Euler quand le tangage vaut ±90°\u00a0: le cap et le roulis tournent alors autour du même axe, et seule leur différence (ou leur somme) compte. L’orientation reste atteignable, mais les angles doivent sauter pour la suivre.',
    notation: 'p = \\pm 90°',
    sections: ['chapitre-2/blocage-cardan#blocage-cardan', 'chapitre-2/limites-euler#euler-avantages'],
  },
  {
    id: 'camera-orbitale',
    term: 'caméra orbitale',
    forms: ['caméra orbitale', 'caméras orbitales'],
    english: ['orbit camera', 'orbital camera'],
    definition:
      'Une caméra placée sur une sphère autour d’une cible et réglée par un cap, un tangage et une distance\u00a0: un usage direct des coordonnées sphériques.',
    notation: 'C = T - d\\,\\mathbf{u}(h ; p)',
    sections: ['chapitre-1/polaires-3d#usages-polaires'],
  },
  {
    id: 'cap',
    term: 'cap',
    forms: ['cap', 'caps', 'lacet'],
    english: ['heading', 'yaw'],
    definition:
      'La rotation autour de l’axe vertical y, positive quand le nez tourne vers la droite\u00a0; le premier des trois angles d’Euler du cours. L’aéronautique dit lacet pour la rotation, à peu près la même.',
    notation: 'h',
    sections: ['chapitre-1/spheriques-jeu#spheriques-jeu', 'chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'conjugue',
    term: 'conjugué',
    forms: ['conjugué', 'conjugués'],
    english: ['conjugate'],
    definition:
      'Le quaternion de même partie réelle et de partie vectorielle opposée. Pour un quaternion unitaire, c’est l’inverse\u00a0: la rotation de même axe et d’angle opposé. En général, l’inverse est le conjugué divisé par le carré de la norme.',
    notation: '\\mathbf{q}^* = [w\\ ;\\ -\\mathbf{v}],\\quad \\mathbf{q}^{-1} = \\mathbf{q}^*/\\lVert\\mathbf{q}\\rVert^2',
    sections: ['chapitre-2/quaternions#quaternion-norme-conjugue'],
  },
  {
    id: 'coordonnees-cartesiennes',
    term: 'coordonnées cartésiennes',
    forms: ['coordonnées cartésiennes', 'cartésiennes'],
    english: ['Cartesian coordinates'],
    definition:
      'Les coordonnées d’un point le long des axes d’un repère orthonormé\u00a0: (x\u00a0; y) dans le plan, (x\u00a0; y\u00a0; z) dans l’espace. On y additionne et projette les vecteurs.',
    notation: '(x\\ ;\\ y\\ ;\\ z)',
    sections: ['chapitre-1/cartesiennes-atan2#polaire-vers-cartesien'],
  },
  {
    id: 'coordonnees-cylindriques',
    term: 'coordonnées cylindriques',
    forms: ['coordonnées cylindriques', 'cylindriques'],
    english: ['cylindrical coordinates'],
    definition: 'Les coordonnées polaires du plan $xy$, plus la hauteur $z$\u00a0: une distance à l’axe, un angle et une hauteur.',
    notation: '(r\\ ;\\ \\theta\\ ;\\ z),\\ x = r\\cos\\theta,\\ y = r\\sin\\theta',
    sections: ['chapitre-1/polaires-3d#cylindriques'],
  },
  {
    id: 'coordonnees-polaires',
    term: 'coordonnées polaires',
    forms: ['coordonnées polaires', 'polaires'],
    english: ['polar coordinates'],
    definition:
      'Repérer un point du plan par sa distance r au pôle et par l’angle θ de l’axe polaire à la demi-droite qui le porte, positif dans le sens trigonométrique\u00a0: on tourne de θ, puis on avance de r.',
    notation: '(r\\ ;\\ \\theta),\\ x = r\\cos\\theta,\\ y = r\\sin\\theta',
    sections: [
      'chapitre-1/polaires-plan#polaire-2d',
      'chapitre-1/cartesiennes-atan2#polaire-vers-cartesien',
      'chapitre-1/spheriques-jeu#vecteurs-polaires',
    ],
  },
  {
    id: 'coordonnees-spheriques',
    term: 'coordonnées sphériques',
    forms: ['coordonnées sphériques', 'sphériques'],
    english: ['spherical coordinates'],
    definition:
      'Repérer un point de l’espace par une distance et deux angles. Convention mathématique (repère main droite, z vers le haut)\u00a0: l’azimut θ et l’angle zénithal φ\u00a0; convention des jeux (repère main gauche, y vers le haut)\u00a0: le cap h et le tangage p.',
    notation: '(r\\ ;\\ \\theta\\ ;\\ \\varphi)\\ \\text{ou}\\ (r\\ ;\\ h\\ ;\\ p)',
    sections: [
      'chapitre-1/polaires-3d#spheriques',
      'chapitre-1/spheriques-jeu#spheriques-jeu',
      'chapitre-1/spheriques-jeu#alias-spheriques',
    ],
  },
  {
    id: 'degre',
    term: 'degré',
    forms: ['degré', 'degrés'],
    not: ['degré de liberté', 'degrés de liberté', 'second degré'],
    english: ['degree'],
    definition:
      'L’unité d’angle qui divise le tour en 360\u00a0; elle ne sert qu’à l’affichage et à la saisie, le cœur du cours calcule en radians.',
    notation: '180° = \\pi\\ \\text{rad}',
    sections: ['chapitre-1/polaires-plan#unites-angles'],
  },
  {
    id: 'demi-angle',
    term: 'demi-angle',
    forms: ['demi-angle', 'demi-angles'],
    english: ['half-angle'],
    definition:
      'La moitié $\\theta/2$ de l’angle d’une rotation, qui apparaît dans son quaternion. C’est lui qui fait qu’un tour complet change $\\mathbf{q}$ en $-\\mathbf{q}$, et que l’angle $\\omega$ de slerp est la moitié de l’angle entre les deux orientations.',
    notation: '\\mathbf{q} = [\\cos(\\theta/2)\\ ;\\ \\sin(\\theta/2)\\,\\hat{\\mathbf{n}}]',
    sections: ['chapitre-2/quaternions#quaternion-axe-angle', 'chapitre-2/euler-quaternion#euler-vers-quaternion'],
  },
  {
    id: 'deplacement-angulaire',
    term: 'déplacement angulaire',
    forms: ['déplacement angulaire', 'déplacements angulaires'],
    english: ['angular displacement'],
    definition:
      'La rotation qui mène d’une orientation à une autre, comme un vecteur mène d’un point à un autre. Une orientation est le déplacement angulaire depuis l’orientation de référence.',
    notation: '\\mathbf{d} = \\mathbf{b}\\,\\mathbf{a}^{-1}',
    sections: ['chapitre-2/orientation#deplacement-angulaire', 'chapitre-2/difference-produit-scalaire#quaternion-difference'],
  },
  {
    id: 'derive-numerique',
    term: 'dérive numérique',
    forms: ['dérive numérique', 'dérive'],
    english: ['numerical drift', 'floating-point drift'],
    definition:
      'L’écart qui s’accumule quand on enchaîne des produits de rotations en virgule flottante\u00a0: la matrice cesse d’être orthogonale, le quaternion d’être unitaire. On la corrige par réorthonormalisation ou renormalisation\u00a0; l’angle perdu ne revient pas.',
    sections: ['chapitre-2/matrices#derive-matrices'],
  },
  {
    id: 'determinant',
    term: 'déterminant',
    forms: ['déterminant', 'déterminants'],
    english: ['determinant'],
    definition:
      'Le volume orienté qu’engendrent les trois lignes d’une matrice 3×3. Une matrice de rotation a pour déterminant +1\u00a0; −1 signale une symétrie, qui change la main du repère.',
    notation: '\\det M = +1',
    sections: ['chapitre-2/matrices#matrices', 'chapitre-2/blocage-cardan#blocage-cardan'],
  },
  {
    id: 'difference-orientations',
    term: 'différence de deux orientations',
    forms: ['différence de deux orientations'],
    english: ['quaternion difference', 'relative rotation'],
    definition:
      'Le quaternion d qui mène de l’orientation a à l’orientation b autour des axes du monde, tel que $\\mathbf{d}\\,\\mathbf{a} = \\mathbf{b}$\u00a0; dans les axes de l’objet, c’est $\\mathbf{a}^{-1}\\mathbf{b}$.',
    notation: '\\mathbf{d} = \\mathbf{b}\\,\\mathbf{a}^{-1}',
    sections: ['chapitre-2/difference-produit-scalaire#quaternion-difference'],
  },
  {
    id: 'direction',
    term: 'direction',
    forms: ['direction', 'directions'],
    english: ['direction'],
    definition:
      'Ce vers quoi pointe un vecteur, indépendamment de sa longueur\u00a0: deux nombres libres (deux angles, ou un vecteur unitaire, dont les trois composantes vérifient $\\lVert \\mathbf{u} \\rVert = 1$). Une direction n’a pas d’orientation\u00a0: tordre une flèche autour d’elle-même ne la change pas.',
    notation: '\\mathbf{u} = (\\cos p \\sin h\\ ;\\ -\\sin p\\ ;\\ \\cos p \\cos h)',
    sections: ['chapitre-2/orientation#orientation-direction', 'chapitre-1/spheriques-jeu#vecteurs-polaires'],
  },
  {
    id: 'exponentielle',
    term: 'exponentielle d’un quaternion',
    forms: ['exponentielle', 'exponentielles'],
    english: ['quaternion exponential', 'exp map'],
    definition:
      'L’inverse du logarithme\u00a0: elle change le vecteur $\\alpha\\,\\hat{\\mathbf{n}}$ en quaternion unitaire de demi-angle $\\alpha$ autour de $\\hat{\\mathbf{n}}$. L’exponentielle du vecteur nul est l’identité.',
    notation: '\\exp[0\\ ;\\ \\alpha\\,\\hat{\\mathbf{n}}] = [\\cos\\alpha\\ ;\\ \\sin\\alpha\\,\\hat{\\mathbf{n}}]',
    sections: ['chapitre-2/log-exp-puissance#quaternion-log-exp-puissance'],
  },
  {
    id: 'forme-canonique',
    term: 'forme canonique',
    forms: ['forme canonique', 'formes canoniques'],
    english: ['canonical form', 'canonical set'],
    definition:
      'L’écriture choisie, une seule par point ou par orientation, parmi tous les alias. Polaires\u00a0: $r \\geq 0$, $-180° < \\theta \\leq 180°$, $\\theta = 0$ si $r = 0$. Angles d’Euler\u00a0: $-180° < h \\leq 180°$, $-90° \\leq p \\leq 90°$, $-180° < b \\leq 180°$, et $b = 0$ si $\\lvert p \\rvert = 90°$.',
    sections: [
      'chapitre-1/alias-polaires#forme-canonique-polaire',
      'chapitre-1/spheriques-jeu#alias-spheriques',
      'chapitre-2/limites-euler#alias-euler',
    ],
  },
  {
    id: 'hypersphere',
    term: 'hypersphère',
    forms: ['hypersphère', 'hypersphères'],
    english: ['hypersphere', '3-sphere', 'unit 4D sphere'],
    definition:
      'La sphère de rayon 1 de l’espace à quatre dimensions, où vivent les quaternions unitaires. Slerp en suit un grand arc\u00a0; nlerp suit la corde, puis revient sur l’hypersphère en normalisant.',
    notation: 'w^2 + x^2 + y^2 + z^2 = 1',
    sections: ['chapitre-2/slerp#slerp', 'chapitre-2/nlerp#nlerp'],
  },
  {
    id: 'identite',
    term: 'identité',
    forms: ['quaternion identité', 'identité'],
    english: ['identity', 'identity quaternion'],
    definition:
      'La rotation nulle\u00a0: le quaternion $[1\\ (0\\ 0\\ 0)]$, la matrice $I$. Le quaternion $[-1\\ (0\\ 0\\ 0)]$ décrit la même orientation, mais n’est pas l’élément neutre du produit.',
    notation: '\\mathbf{1} = [1\\ (0\\ 0\\ 0)]',
    sections: ['chapitre-2/quaternions#quaternion-negation-identite'],
  },
  {
    id: 'interpolation-lineaire',
    term: 'interpolation linéaire (lerp)',
    forms: ['interpolation linéaire', 'lerp'],
    english: ['linear interpolation', 'lerp'],
    definition:
      'Le point du segment de $\\mathbf{a}$ à $\\mathbf{b}$ qui en parcourt la fraction $\\beta$\u00a0: $\\beta = 0$ donne $\\mathbf{a}$, $\\beta = 1$ donne $\\mathbf{b}$, à vitesse constante si β croît régulièrement. Appliquée angle par angle aux angles d’Euler, elle prend souvent le mauvais chemin.',
    notation: '\\operatorname{lerp}(\\mathbf{a}, \\mathbf{b}, \\beta) = \\mathbf{a} + \\beta\\,(\\mathbf{b} - \\mathbf{a})',
    sections: ['chapitre-2/interpolation-euler#lerp', 'chapitre-2/interpolation-euler#interpolation-euler'],
  },
  {
    id: 'latitude',
    term: 'latitude',
    forms: ['latitude', 'latitudes'],
    english: ['latitude'],
    definition:
      'L’angle d’un point au-dessus de l’équateur, de −90° au pôle Sud à 90° au pôle Nord\u00a0: 90° moins l’angle zénithal. Le tangage des jeux en est l’opposé.',
    notation: '90° - \\varphi',
    sections: ['chapitre-1/polaires-3d#spheriques'],
  },
  {
    id: 'logarithme',
    term: 'logarithme d’un quaternion',
    forms: ['logarithme', 'logarithmes'],
    english: ['quaternion logarithm', 'log map'],
    definition:
      'Le vecteur $\\alpha\\,\\hat{\\mathbf{n}}$ tiré d’un quaternion unitaire de demi-angle $\\alpha$ autour de $\\hat{\\mathbf{n}}$, écrit comme un quaternion de partie réelle nulle\u00a0; il rend possible de prendre une fraction de rotation.',
    notation: '\\log\\mathbf{q} = [0\\ ;\\ \\alpha\\,\\hat{\\mathbf{n}}],\\ \\alpha = \\theta/2',
    sections: ['chapitre-2/log-exp-puissance#quaternion-log-exp-puissance'],
  },
  {
    id: 'longitude',
    term: 'longitude',
    forms: ['longitude', 'longitudes'],
    english: ['longitude'],
    definition:
      'L’angle d’un méridien à l’est ou à l’ouest du méridien d’origine, dans $]{-180°}\\ ;\\ 180°]$\u00a0: en coordonnées sphériques, l’azimut.',
    notation: '\\theta',
    sections: ['chapitre-1/polaires-3d#spheriques'],
  },
  {
    id: 'matrice-orthogonale',
    term: 'matrice orthogonale',
    forms: ['matrice orthogonale', 'matrices orthogonales'],
    english: ['orthogonal matrix'],
    definition:
      'Une matrice dont les lignes sont des vecteurs unitaires deux à deux perpendiculaires\u00a0: son inverse est sa transposée. De déterminant +1, c’est une rotation\u00a0; de déterminant −1, une rotation suivie d’une symétrie.',
    notation: 'M M^{\\mathsf{T}} = I',
    sections: ['chapitre-2/matrices#matrices', 'chapitre-2/matrices#derive-matrices'],
  },
  {
    id: 'matrice-rotation',
    term: 'matrice de rotation',
    forms: ['matrice de rotation', 'matrices de rotation'],
    english: ['rotation matrix'],
    definition:
      'La matrice $3 \\times 3$, orthogonale et de déterminant +1, qui fait passer du repère de l’objet au repère du monde\u00a0; avec les vecteurs-lignes du cours, sa ligne $i$ est l’axe $i$ de l’objet exprimé dans le monde.',
    notation: '\\mathbf{v}_{\\text{monde}} = \\mathbf{v}_{\\text{objet}}\\,M,\\quad M = B \\cdot P \\cdot H',
    sections: [
      'chapitre-2/matrices#matrices',
      'chapitre-2/euler-matrice#euler-vers-matrice',
      'chapitre-2/quaternion-matrice#quaternion-vers-matrice',
    ],
  },
  {
    id: 'nlerp',
    term: 'nlerp',
    forms: ['nlerp'],
    english: ['nlerp', 'normalized lerp'],
    definition:
      'L’interpolation linéaire de deux quaternions, suivie d’une normalisation\u00a0: le même chemin que slerp, moins cher, mais pas à vitesse constante (plus rapide au milieu). Le signe se choisit d’abord, comme pour slerp.',
    notation:
      '\\operatorname{nlerp}(\\mathbf{q}_0, \\mathbf{q}_1, t) = \\dfrac{(1-t)\\,\\mathbf{q}_0 + t\\,\\mathbf{q}_1}{\\lVert (1-t)\\,\\mathbf{q}_0 + t\\,\\mathbf{q}_1 \\rVert}',
    sections: ['chapitre-2/nlerp#nlerp'],
  },
  {
    id: 'norme',
    term: 'norme',
    forms: ['norme', 'normes'],
    not: ['norme ISO'],
    english: ['norm', 'magnitude', 'length'],
    definition:
      'La longueur d’un vecteur ou d’un quaternion, racine de la somme des carrés de ses composantes. Un quaternion de rotation est de norme 1.',
    notation: '\\lVert \\mathbf{q} \\rVert = \\sqrt{w^2 + x^2 + y^2 + z^2}',
    sections: ['chapitre-2/quaternions#quaternion-norme-conjugue', 'chapitre-1/spheriques-jeu#vecteurs-polaires'],
  },
  {
    id: 'orientation',
    term: 'orientation',
    forms: ['orientation', 'orientations'],
    english: ['orientation', 'attitude'],
    definition:
      'La façon dont un objet est tourné, ses trois axes compris\u00a0: trois nombres (une direction et une torsion autour d’elle). C’est un état, comme un point\u00a0; la rotation qui y mène est un déplacement angulaire.',
    sections: ['chapitre-2/orientation#orientation-direction', 'chapitre-2/orientation#deplacement-angulaire'],
  },
  {
    id: 'orientation-reference',
    term: 'orientation de référence',
    forms: ['orientation de référence'],
    english: ['upright orientation', 'identity orientation'],
    definition:
      'L’orientation des axes du monde, d’où partent les rotations\u00a0: l’objet n’y est pas tourné, sa matrice est l’identité. On ne dit pas «\u00a0droite\u00a0», qui se confondrait avec la direction.',
    sections: ['chapitre-2/orientation#deplacement-angulaire', 'chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'partie-reelle',
    term: 'partie réelle, partie vectorielle',
    forms: ['partie réelle', 'partie vectorielle'],
    english: ['scalar part', 'real part', 'vector part', 'imaginary part'],
    definition:
      'Les deux morceaux d’un quaternion $[w\\ ;\\ \\mathbf{v}]$\u00a0: le nombre $w$ et le vecteur $\\mathbf{v} = (x\\ y\\ z)$. Pour une rotation, $w = \\cos(\\theta/2)$ et $\\mathbf{v} = \\sin(\\theta/2)\\,\\hat{\\mathbf{n}}$.',
    notation: '\\mathbf{q} = [w\\ ;\\ \\mathbf{v}] = [w\\ (x\\ y\\ z)]',
    sections: ['chapitre-2/quaternions#quaternion-axe-angle'],
  },
  {
    id: 'plus-court-chemin',
    term: 'plus court chemin',
    forms: ['plus court chemin'],
    english: ['shortest path', 'shortest arc'],
    definition:
      'Des deux rotations autour du même axe qui mènent d’une orientation à une autre, celle de moins de 180°. Pour l’interpolation des quaternions, elle s’obtient en remplaçant $\\mathbf{q}_1$ par $-\\mathbf{q}_1$ quand $\\mathbf{q}_0 \\cdot \\mathbf{q}_1 < 0$.',
    notation: '\\mathbf{q}_0 \\cdot \\mathbf{q}_1 \\geq 0',
    sections: ['chapitre-2/slerp#slerp', 'chapitre-2/difference-produit-scalaire#quaternion-produit-scalaire'],
  },
  {
    id: 'pole',
    term: 'pôle',
    forms: ['pôle', 'pôles'],
    english: ['pole', 'origin'],
    definition:
      'En coordonnées polaires, l’origine O d’où l’on mesure les distances\u00a0: l’angle n’y est pas défini. Sur la sphère, le haut ou le bas, où le cap n’a plus de sens\u00a0; pour les angles d’Euler, le tangage de ±90°, siège du blocage de cardan.',
    sections: [
      'chapitre-1/polaires-plan#polaire-2d',
      'chapitre-1/spheriques-jeu#alias-spheriques',
      'chapitre-2/blocage-cardan#blocage-cardan',
    ],
  },
  {
    id: 'produit-hamilton',
    term: 'produit de Hamilton',
    forms: ['produit de Hamilton', 'produits de Hamilton'],
    english: ['Hamilton product', 'quaternion multiplication'],
    definition:
      'Le produit de deux quaternions, associatif mais non commutatif\u00a0: le produit $\\mathbf{b}\\,\\mathbf{a}$ enchaîne la rotation $\\mathbf{a}$ puis la rotation $\\mathbf{b}$ autour des axes du monde, de droite à gauche.',
    notation:
      '[w_1 ; \\mathbf{v}_1][w_2 ; \\mathbf{v}_2] = [w_1 w_2 - \\mathbf{v}_1\\cdot\\mathbf{v}_2 ;\\ w_1\\mathbf{v}_2 + w_2\\mathbf{v}_1 + \\mathbf{v}_1\\times\\mathbf{v}_2]',
    sections: ['chapitre-2/produit-quaternions#quaternion-produit', 'chapitre-2/produit-quaternions#quaternion-rotation-vecteur'],
  },
  {
    id: 'produit-scalaire-quaternions',
    term: 'produit scalaire de quaternions',
    forms: ['produit scalaire', 'produits scalaires'],
    english: ['quaternion dot product', 'inner product'],
    definition:
      'La somme des produits des composantes de même rang, $\\cos\\omega$ pour deux quaternions unitaires\u00a0: il mesure leur proximité. Son signe dit lequel de $\\mathbf{q}_1$ et $-\\mathbf{q}_1$ est le plus proche de $\\mathbf{q}_0$\u00a0; la rotation entre les deux orientations vaut $2\\arccos\\lvert\\mathbf{q}_0 \\cdot \\mathbf{q}_1\\rvert$.',
    notation: '\\mathbf{a}\\cdot\\mathbf{b} = w_1 w_2 + x_1 x_2 + y_1 y_2 + z_1 z_2 = \\cos\\omega',
    sections: ['chapitre-2/difference-produit-scalaire#quaternion-produit-scalaire'],
  },
  {
    id: 'puissance',
    term: 'puissance d’un quaternion',
    forms: ['puissance d’un quaternion', 'puissance'],
    english: ['quaternion power', 'quaternion exponentiation'],
    definition:
      'La fraction $t$ d’une rotation\u00a0: même axe, angle $t\\,\\theta$. Elle dépend du signe de $\\mathbf{q}$\u00a0: $\\mathbf{q}^t$ et $(-\\mathbf{q})^t$ diffèrent de $t \\times 360°$.',
    notation: '\\mathbf{q}^t = \\exp(t\\log\\mathbf{q})',
    sections: ['chapitre-2/log-exp-puissance#quaternion-log-exp-puissance'],
  },
  {
    id: 'quaternion',
    term: 'quaternion',
    forms: ['quaternion', 'quaternions'],
    english: ['quaternion'],
    definition:
      'Un nombre à quatre composantes, une partie réelle $w$ et une partie vectorielle $(x\\ y\\ z)$. Unitaire, il représente une rotation d’angle $\\theta$ autour de l’axe $\\hat{\\mathbf{n}}$, avec le demi-angle\u00a0; $\\mathbf{q}$ et $-\\mathbf{q}$ sont la même orientation.',
    notation: '\\mathbf{q} = [w\\ (x\\ y\\ z)] = [\\cos(\\theta/2)\\ ;\\ \\sin(\\theta/2)\\,\\hat{\\mathbf{n}}]',
    sections: [
      'chapitre-2/quaternions#quaternion-axe-angle',
      'chapitre-2/avantages-comparaison#quaternion-avantages',
      'chapitre-2/quaternion-matrice#quaternion-vers-matrice',
      'chapitre-2/euler-quaternion#euler-vers-quaternion',
    ],
  },
  {
    id: 'radian',
    term: 'radian',
    forms: ['radian', 'radians'],
    english: ['radian'],
    definition:
      'L’angle qui intercepte un arc de longueur égale au rayon\u00a0; un tour vaut $2\\pi$ rad. En mathématiques, un angle sans unité est en radians, et le cœur du cours n’en connaît pas d’autre.',
    notation: '\\theta_{\\text{rad}} = \\theta_{\\text{deg}} \\times \\pi/180',
    sections: ['chapitre-1/polaires-plan#unites-angles'],
  },
  {
    id: 'regle-main-gauche',
    term: 'règle de la main gauche',
    forms: ['règle de la main gauche'],
    english: ['left-hand rule'],
    definition:
      'Le pouce de la main gauche le long de l’axe positif, les doigts se replient dans le sens positif de la rotation. Elle donne les signes des trois angles d’Euler du cours, et celui de l’angle d’un quaternion.',
    sections: ['chapitre-2/angles-euler#euler-conventions', 'chapitre-2/quaternions#quaternion-axe-angle'],
  },
  {
    id: 'reorthonormalisation',
    term: 'réorthonormalisation',
    forms: ['réorthonormalisation', 'Gram-Schmidt', 'renormalisation'],
    english: ['re-orthonormalization', 'Gram–Schmidt', 'renormalization'],
    definition:
      'Rendre orthogonale une matrice qui a dérivé (méthode de Gram-Schmidt sur ses lignes), ou unitaire un quaternion (diviser par sa norme). Elle rend la forme, pas l’angle perdu.',
    notation: "\\mathbf{r}_3' = \\mathbf{r}_1' \\times \\mathbf{r}_2',\\quad \\mathbf{q}/\\lVert\\mathbf{q}\\rVert",
    sections: ['chapitre-2/matrices#derive-matrices'],
  },
  {
    id: 'repere-main-droite',
    term: 'repère main droite',
    forms: ['repère main droite', 'repère direct'],
    english: ['right-handed frame', 'right-handed coordinate system'],
    definition:
      'Un repère où, le pouce de la main droite selon x et l’index selon y, le majeur indique z\u00a0: celui des mathématiques et de three.js, z sortant de l’écran. On dit aussi repère direct.',
    sections: ['chapitre-1/polaires-3d#spheriques', 'chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'repere-main-gauche',
    term: 'repère main gauche',
    forms: ['repère main gauche', 'repère indirect'],
    english: ['left-handed frame', 'left-handed coordinate system'],
    definition:
      'Le repère du cours\u00a0: x vers la droite, y vers le haut, z vers l’avant, dans l’écran. Le pouce de la main gauche selon x, l’index selon y, le majeur indique z. On dit aussi repère indirect.',
    sections: ['chapitre-1/spheriques-jeu#spheriques-jeu', 'chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'repere-monde',
    term: 'repère du monde',
    forms: ['repère du monde', 'axes du monde'],
    english: ['world space', 'global frame'],
    definition:
      'Le repère fixe de la scène, commun à tous les objets\u00a0; on dit aussi repère global. Une rotation extrinsèque tourne autour de ses axes.',
    sections: ['chapitre-2/matrices#matrices', 'chapitre-2/produit-quaternions#quaternion-produit'],
  },
  {
    id: 'repere-objet',
    term: 'repère de l’objet',
    forms: ['repère de l’objet', 'axes de l’objet'],
    english: ['object space', 'local space', 'body frame'],
    definition:
      'Le repère attaché à l’objet, qui tourne avec lui\u00a0: l’aile droite, le dos et le nez d’un avion\u00a0; on dit aussi repère local. Une rotation intrinsèque tourne autour de ses axes.',
    sections: ['chapitre-2/matrices#matrices', 'chapitre-2/difference-produit-scalaire#quaternion-difference'],
  },
  {
    id: 'roulis',
    term: 'roulis',
    forms: ['roulis'],
    english: ['bank', 'roll'],
    definition:
      'La rotation autour de l’axe z de l’objet, son nez\u00a0; le troisième angle d’Euler du cours, appliqué après le cap et le tangage. L’aviation nomme inclinaison l’angle lui-même.',
    notation: 'b',
    sections: ['chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'rotations-extrinseques',
    term: 'rotations extrinsèques',
    forms: ['rotations extrinsèques', 'rotation extrinsèque', 'extrinsèques', 'extrinsèque', 'axes fixes'],
    english: ['extrinsic rotations', 'fixed axes'],
    definition:
      'Des rotations successives autour des axes fixes du monde. Les mêmes angles dans l’ordre inverse donnent la même orientation que des rotations intrinsèques\u00a0: intrinsèque h, p, b = extrinsèque b, p, h.',
    sections: ['chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'rotations-intrinseques',
    term: 'rotations intrinsèques',
    forms: ['rotations intrinsèques', 'rotation intrinsèque', 'intrinsèques', 'intrinsèque', 'axes mobiles'],
    english: ['intrinsic rotations', 'moving axes'],
    definition:
      'Des rotations successives autour des axes de l’objet, qui ont bougé avec les rotations précédentes\u00a0: le cap autour de y, puis le tangage autour du nouvel x, puis le roulis autour du nouveau z.',
    sections: ['chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'sens-trigonometrique',
    term: 'sens trigonométrique',
    forms: ['sens trigonométrique'],
    english: ['counterclockwise', 'anticlockwise'],
    definition: 'Le sens contraire des aiguilles d’une montre, sens positif de l’angle polaire\u00a0; on dit aussi sens direct.',
    sections: ['chapitre-1/polaires-plan#polaire-2d'],
  },
  {
    id: 'slerp',
    term: 'slerp',
    forms: ['slerp', 'interpolation sphérique'],
    english: ['slerp', 'spherical linear interpolation'],
    definition:
      'L’interpolation sphérique de deux quaternions unitaires\u00a0: elle suit le grand arc de l’hypersphère à vitesse angulaire constante\u00a0; le choix du signe en fait la rotation la plus courte. ω est l’angle entre les quaternions, la moitié de celui de la rotation.',
    notation:
      '\\operatorname{slerp}(\\mathbf{q}_0, \\mathbf{q}_1, t) = \\frac{\\sin((1-t)\\omega)}{\\sin\\omega}\\,\\mathbf{q}_0 + \\frac{\\sin(t\\omega)}{\\sin\\omega}\\,\\mathbf{q}_1',
    sections: ['chapitre-2/slerp#slerp', 'chapitre-2/log-exp-puissance#quaternion-log-exp-puissance'],
  },
  {
    id: 'tangage',
    term: 'tangage',
    forms: ['tangage'],
    english: ['pitch'],
    definition:
      'La rotation autour de l’axe x de l’objet, l’axe de ses ailes, positive quand le nez descend (règle de la main gauche)\u00a0; le deuxième angle d’Euler du cours. L’aviation nomme assiette l’angle lui-même, positive nez haut.',
    notation: 'p',
    sections: ['chapitre-1/spheriques-jeu#spheriques-jeu', 'chapitre-2/angles-euler#euler-conventions'],
  },
  {
    id: 'transposee',
    term: 'transposée',
    forms: ['transposée', 'transposées'],
    english: ['transpose'],
    definition:
      'La matrice dont les lignes sont les colonnes de M. Pour une matrice de rotation, c’est l’inverse\u00a0: la rotation qui défait M.',
    notation: 'M^{-1} = M^{\\mathsf{T}}',
    sections: ['chapitre-2/matrices#matrices'],
  },
  {
    id: 'unitaire',
    term: 'unitaire',
    forms: ['quaternion unitaire', 'quaternions unitaires', 'vecteur unitaire', 'vecteurs unitaires', 'unitaire', 'unitaires'],
    english: ['unit', 'normalized', 'unit quaternion', 'unit vector'],
    definition:
      'De norme 1. Un vecteur unitaire indique une direction\u00a0; un quaternion unitaire représente une rotation, et les formules de rotation des quaternions ne valent que pour eux.',
    notation: '\\lVert \\mathbf{q} \\rVert = 1',
    sections: ['chapitre-2/quaternions#quaternion-norme-conjugue', 'chapitre-2/orientation#orientation-direction'],
  },
  {
    id: 'vecteur-ligne',
    term: 'vecteur-ligne',
    forms: ['vecteurs-lignes', 'vecteur-ligne'],
    english: ['row vector'],
    definition:
      'Un vecteur écrit en ligne, qui multiplie une matrice par la gauche\u00a0: $\\mathbf{v}^{\\prime} = \\mathbf{v}\\,M$. C’est la convention du cours (et de DirectX)\u00a0; avec des vecteurs-colonnes (OpenGL), la même rotation est la transposée.',
    notation: "\\mathbf{v}' = \\mathbf{v}\\,M",
    sections: ['chapitre-2/matrices#matrices', 'chapitre-2/euler-matrice#euler-vers-matrice'],
  },
  {
    id: 'virgule-flottante',
    term: 'virgule flottante',
    forms: ['virgule flottante', 'simple précision', 'double précision'],
    english: ['floating point', 'single precision (f32)', 'double precision (f64)'],
    definition:
      'L’écriture des réels en machine avec un nombre fixe de chiffres significatifs\u00a0: chaque opération arrondit. En simple précision (f32), l’arrondi est près de neuf ordres de grandeur plus grand qu’en double précision (f64).',
    sections: ['chapitre-2/matrices#derive-matrices'],
  },
  {
    id: 'wrappi',
    term: 'wrapPi',
    forms: ['wrapPi'],
    english: ['wrapPi', 'wrap angle'],
    definition:
      'La fonction qui ramène un angle dans $]{-180°}\\ ;\\ 180°]$ par des tours entiers\u00a0; appliquée à l’écart de deux angles, elle donne le plus court chemin, angle par angle. On a $\\operatorname{wrapPi}(180°) = \\operatorname{wrapPi}(-180°) = 180°$.',
    notation:
      '\\operatorname{wrapPi}(x) = x - 2\\pi\\left\\lfloor \\frac{x + \\pi}{2\\pi} \\right\\rfloor,\\ \\text{puis}\\ {-\\pi} \\mapsto \\pi',
    sections: ['chapitre-2/interpolation-euler#interpolation-euler'],
  },
];

/** The glossary in French alphabetical order. */
export const GLOSSARY = [...TERMS].sort((a, b) => a.term.localeCompare(b.term, 'fr'));

/** A term by its id (undefined if there is none). */
export function glossaryTerm(/** @type {string} */ id) {
  return GLOSSARY.find((t) => t.id === id);
}
