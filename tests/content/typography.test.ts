// scripts/typo-fr.mjs on strings: the no-break space (U+00A0) of French typography goes before
// : ; ? ! and inside « », after words and after math, code and computed values alike; what is
// inside math, code and computed values is never touched.
import { describe, expect, it } from 'vitest';
import { fixMarkdown } from '../../scripts/typo-fr.mjs';

const NBSP = '\u00a0';
/** Shows the no-break spaces, so that a failure reads: `$x$⍽:` expected, `$x$ :` received. */
const visible = (s: string) => s.replaceAll(NBSP, '⍽');

function expectFixed(input: string, expected: string) {
  const actual = fixMarkdown(input);
  expect(visible(actual), `fixMarkdown(${JSON.stringify(input)})`).toBe(visible(expected));
  // fixing twice changes nothing
  expect(visible(fixMarkdown(actual)), `fixMarkdown twice on ${JSON.stringify(input)}`).toBe(visible(expected));
}

describe('typo-fr puts a no-break space before : ; ? ! and inside « », after math too', () => {
  it.each([
    ['after a word, space before', 'le point : ici', `le point${NBSP}: ici`],
    ['after a word, no space', 'vraiment? oui', `vraiment${NBSP}? oui`],
    ['inside guillemets', '« Oï-leur »', `«${NBSP}Oï-leur${NBSP}»`],
  ])('%s', (_, input, expected) => expectFixed(input, expected));

  it.each([
    [':', '$x$ : la suite', `$x$${NBSP}: la suite`],
    [';', 'vaut $-\\sin p$ ; donc', `vaut $-\\sin p$${NBSP}; donc`],
    ['; without a space', 'vaut $y$; donc', `vaut $y$${NBSP}; donc`],
    ['?', 'que vaut $\\omega$ ?', `que vaut $\\omega$${NBSP}?`],
    ['!', 'et $q = -q$ !', `et $q = -q$${NBSP}!`],
    ['» after math', '« $h, p, b$ »', `«${NBSP}$h, p, b$${NBSP}»`],
    ['» after math, no spaces', '«$h$»', `«${NBSP}$h$${NBSP}»`],
    ['a list item that starts with math', '- $(2, 0°)$ : on ne tourne pas', `- $(2, 0°)$${NBSP}: on ne tourne pas`],
    ['after inline code', 'la fonction `slerp` : elle', `la fonction \`slerp\`${NBSP}: elle`],
    [
      'after a computed value',
      'vaut [[= quatDot([1, 0, 0, 0], [1, 0, 0, 0]) | 4 ]] ; donc',
      `vaut [[= quatDot([1, 0, 0, 0], [1, 0, 0, 0]) | 4 ]]${NBSP}; donc`,
    ],
    ['after display math', '$$\nM = B\n$$ :', `$$\nM = B\n$$${NBSP}:`],
  ])('after math or code: %s', (_, input, expected) => expectFixed(input, expected));

  it.each([
    ['inline math', 'soit $f : x \\mapsto y$ ici'],
    ['display math', '$$\n\\{ x : x > 0 \\}\n$$\n'],
    ['inline code', 'écrire `a ? b : c` en JavaScript'],
    ['a computed value', 'soit [[= eulerToMatrix(30°, 45°, 60°)[6] | 4 ]] et rien'],
    ['a widget attribute', '::widget[Légende]{#slerp t=0.5}'],
    ['a URL', 'voir https://example.org/a?b=c ici'],
  ])('leaves %s alone', (_, input) => expectFixed(input, input));

  it('fixes the front matter title and summary, and leaves the other keys', () => {
    const src = '---\ntitle: "Pourquoi ?"\norder: 1\nsummary: "Les angles : cap, tangage, roulis."\n---\nTexte $x$ : fin.\n';
    const want = `---\ntitle: "Pourquoi${NBSP}?"\norder: 1\nsummary: "Les angles${NBSP}: cap, tangage, roulis."\n---\nTexte $x$${NBSP}: fin.\n`;
    expect(visible(fixMarkdown(src))).toBe(visible(want));
  });
});
