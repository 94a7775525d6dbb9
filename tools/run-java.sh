#!/usr/bin/env bash
# Runs a main class of the project (main or test scope) with the Maven classpath:
#   tools/run-java.sh org.visitortracker.core.detect.DetectionBenchmark data/vtest.avi ...
# Compiles first (mvn test-compile) unless NO_BUILD=1.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
if [ "${NO_BUILD:-0}" != 1 ]; then mvn -q -B -o test-compile >/dev/null; fi
cp_file=target/classpath.txt
if [ ! -s "$cp_file" ] || [ pom.xml -nt "$cp_file" ]; then
  mvn -q -B -o dependency:build-classpath -Dmdep.outputFile="$cp_file" >/dev/null
fi
export OPENCV_LOG_LEVEL=ERROR OPENCV_FFMPEG_LOGLEVEL=-8
exec java -Djava.library.path=/usr/lib/jni -cp "target/classes:target/test-classes:$(cat "$cp_file")" "$@"
