// igltut-steps.js: decodes uint16 steps of a float range (igltut/viewer/steps.py encode):
// out[j] = lo[j % c] + step[j % c] * q[j], c = lo.length components per row. Shared by the
// saved page (html.runtime puts it before igltut-view.js) and the frame player (_esm.module_text).
function decodeSteps(q, lo, step, out) {
  var c = lo.length;
  for (var j = 0; j < q.length; j++) out[j] = lo[j % c] + step[j % c] * q[j];
  return out;
}
