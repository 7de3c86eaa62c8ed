// Debian's chromium, headless, through playwright-core (npm; it never downloads a browser): what
// the browser tests share. `launch(test)` exits the test with a message naming what is missing.
import fs from 'node:fs';

export const chromiumPath = process.env.GC_CHROMIUM || '/usr/bin/chromium';

export async function launch(test) {
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    console.error(test + ': playwright-core is not installed in tests/browser (run tools/setup): ' + e.message);
    process.exit(1);
  }
  if (!fs.existsSync(chromiumPath)) {
    console.error(test + ': no chromium at ' + chromiumPath + ' (run tools/setup)');
    process.exit(1);
  }
  return chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
}
