// igltut-label-place.js: puts a label (a span over a w x h view) at the 3-D point held in
// the THREE.Vector3 v, projected in place by `camera` (its matrices current); hidden
// outside the depth range. Shared by the saved page (html.runtime puts it before
// igltut-view.js) and the live view's labels (igltut-labels.js, _esm.module_text).
function placeLabel(span, v, camera, w, h) {
  v.project(camera);
  span.style.display = v.z > -1 && v.z < 1 ? "" : "none";
  span.style.transform = "translate(" + ((v.x + 1) / 2 * w).toFixed(1) + "px, " +
    ((1 - v.y) / 2 * h).toFixed(1) + "px) translate(-50%, -50%)";
}
