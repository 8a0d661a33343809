"""child.py: one side of the MuJoCo acceptance run (issue 20): render with
MuJoCo's own Python renderers on whichever GL library the loader gives this
process, and save the images for run.py to compare.

    child.py OUT.npz JOB.json

Run by run.py in a subprocess of its own, once with ilumina (LD_LIBRARY_PATH
naming ilumina's build/lib) and once with Mesa; MUJOCO_GL (osmesa, glx or
glfw) is set by run.py before this file imports mujoco. JOB is a JSON object:
  {"kind": "mujoco", "models": [XML paths], "width": W, "height": H,
   "samples": [4, 0], "shadowsize": N (optional: overrides the models')}
      every model through mujoco.Renderer, for each offscreen multisample
      count (visual/quality offsamples: 4 is MuJoCo's default, 0 is off), in
      colour, depth and segmentation; a model whose name starts with "fog"
      with the scene's fog flag (mjRND_FOG) on; one whose name starts with "text"
      also with labels (mjvOption.label) and overlay text drawn through the
      low-level mjr API (mjr_render, mjr_overlay, mjr_readPixels), which
      mujoco.Renderer does not draw;
  {"kind": "dm_control", "tasks": [[domain, task]], "width": W, "height": H,
   "samples": N, "shadowsize": N (both optional: override the task's model)}
      each task of dm_control's suite through physics.render, in colour,
      depth and segmentation, and colour with a dm_control TextOverlay.
Every image is saved under "MODEL/SAMPLES/MODE" (dm_control: "DOMAIN/-/MODE").
Depth is saved as the window depth GL wrote, in [0, 1], recovered from the
metres the renderers return (both of them map distance d to window depth
n (f - d) / (d (f - n)), MuJoCo's reversed Z, with or without
ARB_clip_control). "info" holds a JSON object: the GL library files mapped into
this process (read from /proc/self/maps), GL_RENDERER, GL_VERSION,
GL_EXTENSIONS, the GL errors glGetError reported after each render (MuJoCo
checks none itself), MuJoCo's warnings, and an error text if rendering
stopped.

ILUMINA_MUJOCO_PERTURB (run.py --self-test) changes what is drawn, so that
run.py can show that each of its checks fails when it should: "shadow" turns
the scene's shadows off (colour changes), "znear" doubles the near plane
(window depth changes, coverage does not), "camera" moves the camera by a few
pixels (everything changes); "samples0" draws every image without
multisampling (the colour of the 4x images changes at the edges); "softpipe" is run.py's: that side draws on
Mesa's softpipe.
"""
import ctypes
import json
import os
import sys
import traceback

import numpy as np

PERTURB = os.environ.get("ILUMINA_MUJOCO_PERTURB", "")
GL_NO_ERROR = 0
GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS = 0x1F00, 0x1F01, 0x1F02, 0x1F03
ERROR_NAMES = {0x0500: "GL_INVALID_ENUM", 0x0501: "GL_INVALID_VALUE", 0x0502: "GL_INVALID_OPERATION",
               0x0503: "GL_STACK_OVERFLOW", 0x0504: "GL_STACK_UNDERFLOW", 0x0505: "GL_OUT_OF_MEMORY",
               0x0506: "GL_INVALID_FRAMEBUFFER_OPERATION"}


def gl_libraries():
    """The GL, GLX and OSMesa files mapped into this process, resolved."""
    libs = set()
    with open("/proc/self/maps") as f:
        for line in f:
            parts = line.split(None, 5)
            if len(parts) == 6:
                path = parts[5].strip()
                base = os.path.basename(path)
                if base.startswith(("libOSMesa", "libGL", "libGLX", "libOpenGL", "libilumina", "libgallium",
                                    "swrast_dri", "libglapi")):
                    libs.add(os.path.realpath(path))
    return sorted(libs)


class GL:
    """glGetString and glGetError from the library that is drawing: the
    OSMesa or GL library already loaded (dlopen by soname returns it)."""
    def __init__(self, backend):
        name = "libOSMesa.so.8" if backend == "osmesa" else "libGL.so.1"
        lib = ctypes.CDLL(name)
        self.get_string = lib.glGetString
        self.get_string.restype = ctypes.c_char_p
        self.get_string.argtypes = [ctypes.c_uint]
        self.get_error = lib.glGetError
        self.get_error.restype = ctypes.c_uint

    def errors(self):
        out = []
        for _ in range(32):
            e = self.get_error()
            if e == GL_NO_ERROR:
                break
            out.append(ERROR_NAMES.get(e, hex(e)))
        return out

    def strings(self):
        def s(name):
            v = self.get_string(name)
            return v.decode() if v else None
        return {"vendor": s(GL_VENDOR), "renderer": s(GL_RENDERER), "version": s(GL_VERSION),
                "extensions": s(GL_EXTENSIONS)}


def window_depth(metres, near, far):
    d = metres.astype(np.float64)
    return near * (far - d) / (d * (far - near))


def model_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def probe(info, backend):
    """GL's strings from a context of MuJoCo's own kind, made before
    MuJoCo's renderer checks them (so they are known when it refuses)."""
    from mujoco.gl_context import GLContext
    ctx = GLContext(64, 64)
    ctx.make_current()
    info.update(GL(backend).strings())
    ctx.free()


def render_mujoco(job, images, info, backend):
    import mujoco
    w, h = job["width"], job["height"]
    gl = None
    for path in job["models"]:
        name = model_name(path)
        for samples in job["samples"]:
            model = mujoco.MjModel.from_xml_path(path)
            model.vis.quality.offsamples = samples
            if job.get("shadowsize") is not None:
                model.vis.quality.shadowsize = job["shadowsize"]
            if PERTURB == "samples0":
                model.vis.quality.offsamples = 0
            if PERTURB == "znear":
                model.vis.map.znear *= 2
            elif PERTURB == "camera":
                model.cam_pos[0][0] += 0.03
            model.vis.global_.offwidth = max(w, 64)
            model.vis.global_.offheight = max(h, 64)
            data = mujoco.MjData(model)
            mujoco.mj_forward(model, data)
            option = mujoco.MjvOption()
            text = name.startswith("text")
            if text:
                option.label = mujoco.mjtLabel.mjLABEL_BODY
            key = "%s/%d/" % (name, samples)
            with mujoco.Renderer(model, h, w) as r:
                if PERTURB == "shadow":
                    r.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
                if name.startswith("fog"):
                    r.scene.flags[mujoco.mjtRndFlag.mjRND_FOG] = True
                if gl is None:
                    gl = GL(backend)
                    info["errors"] = {}
                gl.errors()
                r.update_scene(data, camera="view", scene_option=option)
                images[key + "colour"] = r.render()
                info["errors"][key + "colour"] = gl.errors()
                r.enable_depth_rendering()
                r.update_scene(data, camera="view", scene_option=option)
                extent = model.stat.extent
                near = float(np.float32(model.vis.map.znear * extent))
                far = float(np.float32(model.vis.map.zfar * extent))
                images[key + "depth"] = window_depth(r.render(), near, far)
                info["errors"][key + "depth"] = gl.errors()
                r.disable_depth_rendering()
                r.enable_segmentation_rendering()
                r.update_scene(data, camera="view", scene_option=option)
                images[key + "segmentation"] = r.render()
                info["errors"][key + "segmentation"] = gl.errors()
                r.disable_segmentation_rendering()
                if text:
                    # the low-level API on the renderer's own contexts: the
                    # scene (with its labels), then overlay text in two
                    # corners, then the pixels
                    r.update_scene(data, camera="view", scene_option=option)
                    con = r._mjr_context
                    r._gl_context.make_current()
                    rect = mujoco.MjrRect(0, 0, w, h)
                    mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
                    mujoco.mjr_render(rect, r.scene, con)
                    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_NORMAL, mujoco.mjtGridPos.mjGRID_TOPLEFT, rect,
                                       "ilumina", "MJ", con)
                    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_BIG, mujoco.mjtGridPos.mjGRID_BOTTOMRIGHT, rect,
                                       "42", None, con)
                    rgb = np.zeros((h, w, 3), np.uint8)
                    mujoco.mjr_readPixels(rgb, None, rect, con)
                    images[key + "overlay"] = np.flipud(rgb)
                    info["errors"][key + "overlay"] = gl.errors()


def render_dm_control(job, images, info, backend):
    import mujoco
    from dm_control import suite
    from dm_control.mujoco import engine
    # dm_control sends MuJoCo's warnings to its log when it is imported
    mujoco.set_mju_user_warning(lambda msg: info["warnings"].append(msg))
    w, h = job["width"], job["height"]
    gl = None
    for domain, task in job["tasks"]:
        env = suite.load(domain, task, task_kwargs={"random": 0})
        env.reset()
        physics = env.physics
        # before the first render makes the context
        if job.get("shadowsize") is not None:
            physics.model.vis.quality.shadowsize = job["shadowsize"]
        if job.get("samples") is not None:
            physics.model.vis.quality.offsamples = job["samples"]
        key = "%s_%s/-/" % (domain, task)
        images[key + "colour"] = physics.render(h, w, camera_id=0)
        if gl is None:
            gl = GL(backend)
            info["errors"] = {}
        extent = physics.model.stat.extent
        near = float(physics.model.vis.map.znear * extent)
        far = float(physics.model.vis.map.zfar * extent)
        images[key + "depth"] = window_depth(physics.render(h, w, camera_id=0, depth=True), near, far)
        images[key + "segmentation"] = physics.render(h, w, camera_id=0, segmentation=True)
        overlay = engine.TextOverlay(title="ilumina", body=domain)
        images[key + "overlay"] = physics.render(h, w, camera_id=0, overlays=[overlay])
        with physics.contexts.gl.make_current():
            info["errors"][key + "all"] = gl.errors()
        env.close()


def main():
    out, job_path = sys.argv[1], sys.argv[2]
    with open(job_path) as f:
        job = json.load(f)
    backend = os.environ.get("MUJOCO_GL", "")
    images = {}
    info = {"warnings": [], "error": None}
    import mujoco
    mujoco.set_mju_user_warning(lambda msg: info["warnings"].append(msg))
    try:
        probe(info, backend)
        if job["kind"] == "mujoco":
            render_mujoco(job, images, info, backend)
        else:
            render_dm_control(job, images, info, backend)
    except Exception as e:  # MuJoCo's fatal errors arrive as exceptions
        info["error"] = "%s: %s" % (type(e).__name__, e)
        info["traceback"] = traceback.format_exc()
    info["libraries"] = gl_libraries()
    images["info"] = np.array(json.dumps(info))
    np.savez(out, **images)


if __name__ == "__main__":
    main()
