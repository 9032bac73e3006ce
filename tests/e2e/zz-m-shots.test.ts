// temporary: screenshots of lesson 16 (not committed)
import { it } from 'vitest';
import { newPage, openSite, waitLive } from './browser';

it('shots', async () => {
  const site = await openSite();
  for (const [name, vp] of [['desk', { width: 1280, height: 900 }], ['phone', { width: 390, height: 844 }]] as const) {
    const { context, page } = await newPage(site, { viewport: vp });
    await page.goto(`${site.url}/chapitre-2/avantages-comparaison/`, { waitUntil: 'networkidle' });
    await page.screenshot({ path: `/tmp/m-shots/${name}-top.png` });
    for (const id of ['quaternion-avantages', 'comparaison']) {
      const fig = page.locator(`figure[data-instance="${id}"]`);
      await fig.scrollIntoViewIfNeeded();
      await waitLive(page, id);
      await page.waitForTimeout(400);
      await fig.screenshot({ path: `/tmp/m-shots/${name}-${id}.png` });
      // the phone: the view while a lower control is focused (sticky view)
      if (name === 'phone') {
        await fig.locator('input[type="range"]').last().focus();
        await page.waitForTimeout(300);
        await page.screenshot({ path: `/tmp/m-shots/${name}-${id}-sticky.png` });
      }
    }
    await context.close();
  }
  await site.close();
}, 120_000);
