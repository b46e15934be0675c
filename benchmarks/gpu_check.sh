set -x
python3 -c "import moderngl; c=moderngl.create_standalone_context(backend='egl'); print(c.info['GL_RENDERER'], c.info['GL_VERSION'])"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
timeout 420 python3 -m pytest -q -x -p no:cacheprovider --ignore tests/test_fuzz.py 2>&1 | tail -25
python3 -m rgraph bench full default --size 1920x1080 --frames 100 --warmup 10 2>&1 | tail -14
python3 -m rgraph bench full mirror --size 1920x1080 --frames 100 --warmup 10 2>&1 | tail -3
