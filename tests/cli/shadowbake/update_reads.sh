# -u hashes only what a bake reads (issue 21, item 5): the light, the
# casters' geometry and transforms, and the baked object's geometry and
# texture coordinates. Each row of the table edits one key of the scene (or
# an option); an ignored key leaves the bake skipped (-v says up to date and
# the output keeps its bytes), a read key makes it again. The depfile lists
# the scene whatever it is.
source "$TEXKIT_CLI_LIB"
# scene.py KEY=JSON...: the scene with those keys replaced (dotted paths).
cat >scene.py <<'PY'
import json, sys
s = {"camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "fov": 40},
     "image": {"width": 64, "height": 48},
     "ambient": [0.1, 0.1, 0.1],
     "lights": [{"name": "key", "type": "spot", "position": [1, 4, 1], "direction": [-0.25, -1, -0.25],
                 "cone": 40, "color": [1, 1, 1], "shadow_bias": 0.01},
                {"name": "fill", "type": "directional", "direction": [0, -1, 0]}],
     "objects": [{"name": "floor", "type": "triangles",
                  "positions": [[-2, 0, 2], [2, 0, 2], [2, 0, -2], [-2, 0, 2], [2, 0, -2], [-2, 0, -2]],
                  "stq": [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 0, 1], [1, 1, 1], [0, 1, 1]],
                  "material": {"diffuse": [0.8, 0.8, 0.8]}},
                 {"name": "box", "type": "cube", "translate": [0, 0.6, 0], "scale": [0.8, 0.8, 0.8],
                  "material": {"diffuse": [0.9, 0.2, 0.2]}},
                 {"name": "ghost", "type": "sphere", "translate": [0, 1, 1.5], "casts_shadows": False}]}
for arg in sys.argv[1:]:
    if arg.startswith("--"):
        continue
    path, value = arg.split("=", 1)
    node = s
    keys = [int(k) if k.isdigit() else k for k in path.split(".")]
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = json.loads(value)
print(json.dumps(s, indent=1 if "--spaced" in sys.argv else None))
PY
bake() { shadowbake scene.json --light key --bake-object floor -o floor.exr --size 64 --map-size 128 \
  --light-radius "${RADIUS:-0.2}" --light-samples "${SAMPLES:-4}" -u -v --depfile floor.d 2>log.txt; }
python3 scene.py >scene.json
bake
grep -q "up to date" log.txt && { cat log.txt; fail "the first bake was skipped"; }
# check KIND WHAT [OPTIONS]: a bake of scene.json is skipped (KIND ignored)
# or made again (KIND read).
check() {
  local kind=$1 what=$2
  cp floor.exr before.exr
  bake
  grep -q "^floor.exr: scene.json" floor.d || { cat floor.d; fail "$what: the depfile does not list the scene"; }
  if [ "$kind" = ignored ]; then
    grep -q "floor.exr: up to date" log.txt || { cat log.txt; fail "$what re-baked the shadow (it does not read it)"; }
    grep -q "render\|baking" log.txt && { cat log.txt; fail "$what: a skipped bake did some work"; }
    same_bytes floor.exr before.exr
  else
    grep -q "up to date" log.txt && { cat log.txt; fail "$what did not re-bake the shadow (it reads it)"; }
  fi
  echo "$kind: $what"
  python3 scene.py >scene.json  # back to the first scene, and bake it again
  bake
}
while IFS='|' read -r kind what edit; do
  python3 scene.py $edit >scene.json
  check "$kind" "$what"
done <<'TABLE'
ignored|the camera's fov|camera.fov=42
ignored|the camera's position|camera.position=[1,3,6]
ignored|the image's size|image.width=128
ignored|the ambient light|ambient=[0.3,0.3,0.3]
ignored|a material's diffuse|objects.1.material.diffuse=[0.1,0.9,0.1]
ignored|the baked object's material|objects.0.material.diffuse=[0.5,0.5,0.5]
ignored|the light's colour|lights.0.color=[1,0.5,0.5]
ignored|another light|lights.1.direction=[0,-1,0.5]
ignored|an object that casts no shadow|objects.2.translate=[0,1,1.4]
ignored|the scene's spacing|--spaced
read|the light's position|lights.0.position=[1.2,4,1]
read|the light's direction|lights.0.direction=[-0.2,-1,-0.25]
read|the light's cone|lights.0.cone=42
read|the light's shadow_bias|lights.0.shadow_bias=0.02
read|a caster's transform|objects.1.translate=[0.1,0.6,0]
read|a caster's shape|objects.1.type="sphere"
read|whether an object casts|objects.2.casts_shadows=true
read|the baked object's size|objects.0.scale=[1.5,1,1.5]
read|the baked object's texture coordinates|objects.0.stq.1=[0.9,0,1]
TABLE
# Options are read too: the light's samples and radius.
SAMPLES=5 check read "--light-samples"
RADIUS=0.25 check read "--light-radius"

# A map (no --bake-object) reads the casters and the light, not the camera.
map() { shadowbake scene.json --light key -o key.exr --size 64 -u -v 2>log.txt; }
map
python3 scene.py camera.fov=42 objects.0.material.diffuse=[0,0,0] >scene.json
map
grep -q "key.exr: up to date" log.txt || { cat log.txt; fail "a map was made again for the camera's fov"; }
python3 scene.py objects.1.translate=[0.1,0.6,0] >scene.json
map
grep -q "up to date" log.txt && { cat log.txt; fail "a map was not made again for a moved caster"; }
true
