// The fixed parts of the HTML report's page: its style sheet, the hook that lists script errors on the page, and the three.js viewer script.
#pragma once

namespace remesh::eval::detail {

inline constexpr const char* kStyle = R"(<style>
body{font-family:system-ui,sans-serif;margin:20px;color:#222;max-width:1180px}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;font-size:.92em}th,td{padding:2px 8px;text-align:left;border-bottom:1px solid #eee}
table.worst td{text-align:right}.row{display:flex;gap:6px;flex-wrap:wrap}
img.render{border:1px solid #ddd;image-rendering:auto}.swatch{display:inline-block;width:.9em;height:.9em;
vertical-align:middle;margin:0 4px 0 10px;border:1px solid #999}.note{color:#666;font-size:.9em}
svg.chart{border:1px solid #eee;margin:4px}.chart-title{font-size:13px;font-weight:600}
.tick{font-size:10px;fill:#444}.note-text{font-size:9px;fill:#a33}.axis{stroke:#555;fill:none}
.marker{stroke:#c33;stroke-dasharray:3 3;fill:none}#viewer{width:100%;height:480px;border:1px solid #ddd}
#page-errors{color:#b00}pre{font-size:.85em;background:#f7f7f7;padding:8px;overflow:auto}
</style>
)";

/// Records script errors in the page itself, so a reader (and a headless check) sees them.
inline constexpr const char* kErrorHook = R"(<script>
(function(){var box=null,list=[];function add(t){list.push(t);if(!box)box=document.getElementById('page-errors');
if(box){box.textContent=list.join('\n');}}window.addEventListener('error',function(e){add('error: '+e.message);});
var ce=console.error;console.error=function(){add('console.error: '+Array.prototype.join.call(arguments,' '));
return ce.apply(console,arguments);};window.reportErrors=list;})();
</script>
)";

inline constexpr const char* kViewerScript = R"JS(
(function () {
  var box = document.getElementById('viewer');
  function say(t) { box.textContent = t; box.className = 'note'; box.dataset.state = 'off'; }
  if (typeof THREE === 'undefined' || !THREE.GLTFLoader || !THREE.OrbitControls) { say('The viewer scripts did not load.'); return; }
  var probe = document.createElement('canvas');
  if (!(probe.getContext('webgl2') || probe.getContext('webgl'))) {
    say('This browser offers no WebGL, so the interactive view is off; the pictures above show the same mesh.');
    return;
  }
  function decode(b64) { var s = atob(b64), a = new Uint8Array(s.length); for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i); return a; }
  var w = box.clientWidth || 900, h = box.clientHeight || 480;
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(w, h);
  renderer.setClearColor(0xffffff, 1);
  box.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(35, w / h, 0.01, 100);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 0.75));
  var key = new THREE.DirectionalLight(0xffffff, 0.6);
  key.position.set(0.4, 0.6, 1);
  camera.add(key);
  scene.add(camera);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  function draw() { renderer.render(scene, camera); }
  controls.addEventListener('change', draw);
  new THREE.GLTFLoader().parse(decode(QUADMESH_GLB).buffer, '', function (gltf) {
    gltf.scene.traverse(function (o) {
      if (o.isMesh) { // matte, flat, both sides, behind its edges
        o.material = new THREE.MeshLambertMaterial({ vertexColors: !!o.geometry.attributes.color, side: THREE.DoubleSide,
          polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
        if (!o.geometry.attributes.normal) o.geometry.computeVertexNormals();
      }
    });
    scene.add(gltf.scene);
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(decode(QUADMESH_EDGES).buffer), 3));
    var edges = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0x1e1e1e }));
    scene.add(edges);
    document.getElementById('viewer-edges').addEventListener('change', function (e) { edges.visible = e.target.checked; draw(); });
    var sphere = new THREE.Box3().setFromObject(gltf.scene).getBoundingSphere(new THREE.Sphere());
    var r = sphere.radius > 0 ? sphere.radius : 1;
    camera.near = r / 100; camera.far = r * 100;
    camera.position.copy(sphere.center).add(new THREE.Vector3(QUADMESH_EYE[0], QUADMESH_EYE[1], QUADMESH_EYE[2]).normalize().multiplyScalar(2.8 * r));
    camera.updateProjectionMatrix();
    controls.target.copy(sphere.center);
    controls.update();
    draw();
    box.dataset.state = 'ready';
  }, function (err) { say('The embedded .glb could not be read: ' + err); });
})();
)JS";

} // namespace remesh::eval::detail
