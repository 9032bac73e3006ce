// @ts-check
// The French names of the typical mistakes the bank's generators name (`mistakes[].reason`),
// shown after a wrong answer as « erreur reconnue : … ». A test checks every reason has one.

/** @type {Readonly<Record<string, string>>} */
export const MISTAKES = Object.freeze({
  ordre: 'ordre des rotations ou des facteurs',
  transposee: 'transposée',
  conjugue: 'conjugué, la rotation inverse',
  unite: 'degrés et radians confondus',
  'non-canonique': 'forme non canonique',
  convention: 'convention des mathématiciens',
  quadrant: 'quadrant',
  'cos-sin': 'cosinus et sinus échangés',
  'signe-r': 'signe de r',
  'signe-tangage': 'signe du tangage',
  'demi-angle': 'demi-angle',
  signe: 'signe',
  norme: 'norme',
  inversion: 'latitude et angle polaire confondus',
  'chemin-long': 'chemin le plus long',
  'vitesse-constante': 'vitesse de nlerp',
  'atan2-arguments': 'arguments d’atan2 échangés',
  devant: 'caméra placée devant la cible au lieu de derrière',
  'demi-tour': 'divisé par un demi-tour au lieu d’un tour',
  'signe-blocage': 'signe du roulis au blocage de cardan (celui du diaporama)',
  'poids-inverses': 'poids de a et de b échangés',
  intervalles: 'images comptées au lieu des intervalles',
  'sans-wrappi': 'différence d’angles non ramenée par wrapPi',
  'tangage-borne': 'tangage borné à ±90° au lieu d’être pris tel quel',
  'carre-oublie': 'norme de la corde au lieu de son carré',
  'sans-w': 'partie réelle oubliée dans le produit scalaire',
  'trace-seule': 'composante tirée de la trace sans chercher le plus grand carré',
});
