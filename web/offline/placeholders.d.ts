// The placeholders of web/offline/sw.template.js: scripts/build.mjs writes each one's value
// (JSON) in its place when it writes dist/sw.js.
declare const __VERSION__: string;
declare const __BASE__: string;
declare const __FILES__: string[];
declare const __HASHED__: string[];
