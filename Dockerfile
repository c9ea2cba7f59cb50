# askhelp: simulator, policies and operator console on the CPU.
FROM python:3.11-slim

# A compiler for scikit-fmm, which builds from source on some platforms.
RUN apt-get update \
 && apt-get install -y --no-install-recommends build-essential \
 && rm -rf /var/lib/apt/lists/*

# The CPU build of torch first, so nothing pulls a CUDA build.
RUN pip install --no-cache-dir torch==2.13.0 --index-url https://download.pytorch.org/whl/cpu
# A plain install: the console's page, the scenarios and the checkpoints ship inside the
# package, so the sources are not needed once it is installed.
WORKDIR /tmp/askhelp
COPY pyproject.toml setup.py README.md ./
COPY app ./app
COPY policies ./policies
COPY scenarios ./scenarios
COPY static ./static
RUN pip install --no-cache-dir . && rm -rf /tmp/askhelp

WORKDIR /data
VOLUME ["/data"]
EXPOSE 8000
# The console, reachable from outside the container: it prints its two links (driving,
# watching) with their tokens at start. viser stays inside, behind the console's port.
#   docker run --rm -p 8000:8000 -v "$PWD/runs:/data" askhelp
# Headless jobs override the command, e.g.
#   docker run --rm -v "$PWD/runs:/data" askhelp askhelp run --split val --agent nav --episodes 200 --out /data/val
CMD ["askhelp", "console", "--host", "0.0.0.0", "--db", "/data/console.db"]
