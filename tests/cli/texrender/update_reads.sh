# -u of texrender and spheremap --scene hashes what the render reads of the
# scene (issue 21, item 5), not the scene file's bytes: an edit of a key the
# render never reads leaves the output skipped, with its bytes; an edit of
# one it reads renders again. The depfile lists the scene whatever it is.
source "$TEXKIT_CLI_LIB"
cat >scene.py <<'PY'
import json, sys
s = {"camera": {"position": [0, 2, 5], "look_at": [0, 0, 0], "fov": 40, "near": 0.1, "far": 100},
     "image": {"width": 32, "height": 24},
     "lights": [{"name": "sun", "type": "directional", "direction": [0.3, -1, -0.2], "color": [1, 1, 1]}],
     "objects": [{"name": "floor", "type": "plane", "scale": [4, 1, 4], "material": {"diffuse": [0.8, 0.8, 0.8]}},
                 {"name": "ball", "type": "sphere", "translate": [0, 0.5, 0], "material": {"diffuse": [0.9, 0.2, 0.2]}}]}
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
# run KIND TOOL...: the command, made once from the first scene, then again
# after each edit of the table on stdin; KIND says whether the edit is one the
# command ignores (skipped) or reads (made again).
run_table() {
  local out=$1; shift
  python3 scene.py >scene.json
  "$@" -u -v --depfile out.d 2>log.txt
  while IFS='|' read -r kind what edit; do
    cp "$out" before.out
    python3 scene.py $edit >scene.json
    "$@" -u -v --depfile out.d 2>log.txt
    grep -q "^$out: scene.json" out.d || { cat out.d; fail "$what: the depfile does not list the scene"; }
    if [ "$kind" = ignored ]; then
      grep -q "$out: up to date" log.txt || { cat log.txt; fail "$*: $what made it again (it does not read it)"; }
      same_bytes "$out" before.out
    else
      grep -q "up to date" log.txt && { cat log.txt; fail "$*: $what did not make it again (it reads it)"; }
    fi
    echo "$1 $kind: $what"
    python3 scene.py >scene.json
    "$@" -u -v --depfile out.d 2>log.txt
  done
}
run_table out.png texrender scene.json -o out.png <<'TABLE'
ignored|the scene's spacing|--spaced
ignored|an object's name|objects.1.name="orb"
ignored|a light's name|lights.0.name="key"
ignored|casts_shadows|objects.1.casts_shadows=false
read|the camera's fov|camera.fov=42
read|the image's size|image.width=40
read|a material's diffuse|objects.1.material.diffuse=[0.1,0.9,0.1]
read|the light's colour|lights.0.color=[1,0.5,0.5]
read|an object's transform|objects.1.translate=[0.1,0.5,0]
TABLE
run_table depth.exr texrender scene.json --aov depth -o depth.exr <<'TABLE'
ignored|a material's diffuse|objects.1.material.diffuse=[0.1,0.9,0.1]
ignored|the light's colour|lights.0.color=[1,0.5,0.5]
read|the camera's fov|camera.fov=42
read|an object's transform|objects.1.translate=[0.1,0.5,0]
TABLE
run_table cube.exr texrender scene.json --cubemap-at 0,1,2 --size 8 -o cube.exr <<'TABLE'
ignored|the camera's fov|camera.fov=42
ignored|the camera's position|camera.position=[1,2,5]
ignored|the image's size|image.width=40
read|the camera's far|camera.far=3
read|a material's diffuse|objects.1.material.diffuse=[0.1,0.9,0.1]
TABLE
run_table env.exr spheremap --scene scene.json --at 0,1,2 --size 16 -o env.exr <<'TABLE'
ignored|the camera's fov|camera.fov=42
ignored|the image's size|image.width=40
ignored|an object's name|objects.0.name="ground"
read|the camera's frame|camera.look_at=[0,0,1]
read|a material's diffuse|objects.1.material.diffuse=[0.1,0.9,0.1]
TABLE
