import { it } from 'vitest';
import { newPage, openSite, waitLive } from './browser';

it('shots', async () => {
  const site = await openSite();
  for (const [name, vp] of [['desk', { width: 1280, height: 900 }], ['phone', { width: 390, height: 844 }]] as const) {
    const { context, page } = await newPage(site, { viewport: vp });
    await page.goto(`${site.url}/chapitre-2/quaternion-matrice/`, { waitUntil: 'networkidle' });
    for (const id of ['quaternion-vers-matrice', 'matrice-vers-quaternion']) {
      await waitLive(page, id);
      const f = page.locator(`figure[data-instance="${id}"]`);
      await f.scrollIntoViewIfNeeded();
      await page.waitForTimeout(300);
      await f.screenshot({ path: `/tmp/n-${name}-${id}.png` });
      if (name === 'phone') {
        // the sticky view while the controls are in sight
        await f.locator('.widget-controls').scrollIntoViewIfNeeded();
        await page.evaluate(() => window.scrollBy(0, 300));
        await page.waitForTimeout(300);
        await page.screenshot({ path: `/tmp/n-phone-sticky-${id}.png` });
      }
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: `/tmp/n-${name}-top.png` });
    await context.close();
  }
  await site.close();
}, 120_000);
