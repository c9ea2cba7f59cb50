# askhelp: simulator, policies and operator console on the CPU.
FROM python:3.11-slim

# A compiler for scikit-fmm, which builds from source on some platforms.
RUN apt-get update \
 && apt-get install -y --no-install-recommends build-essential \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/askhelp
# The CPU build of torch first, so nothing pulls a CUDA build.
RUN pip install --no-cache-dir torch==2.13.0 --index-url https://download.pytorch.org/whl/cpu
COPY pyproject.toml README.md ./
COPY app ./app
COPY policies ./policies
COPY scenarios ./scenarios
COPY static ./static
RUN pip install --no-cache-dir -e .

ENV ASKHELP_SCENARIOS=/opt/askhelp/scenarios
VOLUME ["/data"]
# Headless evaluation by default; override the command for other jobs, e.g.
#   docker run --rm -v "$PWD/runs:/data" askhelp askhelp run --split transfer --agent expert --out /data/transfer
CMD ["askhelp", "run", "--split", "val", "--agent", "expert", "--gate", "never", "--episodes", "20", "--seed", "0", "--out", "/data/quickstart"]
