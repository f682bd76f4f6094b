// Renders every formula of a JSON list [{where, tex, display}] with KaTeX (Debian's
// libjs-katex) and throwOnError: true; prints one line per formula KaTeX refuses and exits 1
// when there is any.
"use strict";
const fs = require("fs");
const katex = require(process.argv[2]);
const items = JSON.parse(fs.readFileSync(process.argv[3], "utf8"));
let bad = 0;
for (const it of items) {
  try {
    katex.renderToString(it.tex, { displayMode: it.display, throwOnError: true, trust: false, strict: "ignore" });
  } catch (e) {
    bad += 1;
    if (bad <= 60) console.log(`FAIL ${it.where}: ${String(e.message).slice(0, 200)} in: ${it.tex.slice(0, 200)}`);
  }
}
console.log(`${items.length} formulas, ${bad} refused`);
process.exit(bad ? 1 : 0);
