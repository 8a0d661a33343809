"""mujoco_frame.py: bench/run.sh's MuJoCo workloads (issue 20), run with the
python of .venv-mujoco on whichever libOSMesa the loader gives
(MUJOCO_GL=osmesa).

    mujoco_frame.py WORKLOAD FRAMES    prints "WORKLOAD ms-per-frame", or
                                 "WORKLOAD failed" when it cannot render

Workloads (a frame is what a user's loop does: update the scene from the
simulation, render, read the pixels back):
  mujoco_640x480  bench/mujoco_scene.xml through mujoco.Renderer at 640x480:
                  two shadowed lights, a reflective checker floor, a skybox,
                  MuJoCo's default quality (4096x4096 shadow maps, 4x
                  offscreen multisampling)
  dmc_84x84       dm_control's cartpole swingup through physics.render at
                  84x84 from camera 0, as reinforcement learning renders it
Context creation and the first frame (texture uploads) are not timed."""
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    workload, frames = sys.argv[1], int(sys.argv[2])
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    try:
        if workload == "mujoco_640x480":
            import mujoco
            model = mujoco.MjModel.from_xml_path(os.path.join(HERE, "mujoco_scene.xml"))
            data = mujoco.MjData(model)
            renderer = mujoco.Renderer(model, 480, 640)

            def frame():
                mujoco.mj_step(model, data)
                renderer.update_scene(data, camera="view")
                renderer.render()
        elif workload == "dmc_84x84":
            from dm_control import suite
            env = suite.load("cartpole", "swingup", task_kwargs={"random": 0})
            env.reset()

            def frame():
                env.physics.step()
                env.physics.render(84, 84, camera_id=0)
        else:
            sys.exit("usage: mujoco_frame.py mujoco_640x480|dmc_84x84 FRAMES")
        frame()
        start = time.perf_counter()
        for _ in range(frames):
            frame()
        print("%s %.3f" % (workload, (time.perf_counter() - start) * 1000 / frames))
    except Exception as e:  # MuJoCo's fatal errors (a GL it refuses) arrive as exceptions
        print("%s failed" % workload)
        print("%s: %s" % (workload, e), file=sys.stderr)
    sys.stdout.flush()
    os._exit(0)  # the renderers' destructors need the GL module torn down first


if __name__ == "__main__":
    main()
