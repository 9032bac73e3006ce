import { it } from 'vitest';
import { newPage, openSite, waitLive } from './browser';

const URL_ = '/chapitre-2/difference-produit-scalaire/';
it('shots', async () => {
  const site = await openSite();
  for (const [w, h, tag] of [
    [1280, 900, 'desk'],
    [390, 844, 'phone'],
  ] as const) {
    for (const scheme of ['light', 'dark'] as const) {
      const { context, page } = await newPage(site, { viewport: { width: w, height: h }, colorScheme: scheme });
      await page.goto(site.url + URL_, { waitUntil: 'networkidle' });
      for (const id of ['quaternion-difference', 'quaternion-produit-scalaire']) {
        await waitLive(page, id);
        const fig = page.locator(`figure[data-instance="${id}"]`);
        await fig.scrollIntoViewIfNeeded();
        await page.waitForTimeout(400);
        await fig.locator('.widget-stage').screenshot({ path: `/tmp/ch2i/shots/${id}-${tag}-${scheme}.png` });
        if (tag === 'phone' && scheme === 'light') {
          // the sticky view: scroll to the controls and shoot the viewport
          await fig.locator('input[type="range"]').first().scrollIntoViewIfNeeded();
          await page.waitForTimeout(300);
          await page.screenshot({ path: `/tmp/ch2i/shots/${id}-phone-controls.png` });
        }
      }
      if (scheme === 'light') await page.screenshot({ path: `/tmp/ch2i/shots/page-${tag}.png`, fullPage: false });
      await context.close();
    }
  }
  await site.close();
}, 180_000);
