package org.visitortracker.bench;

/**
 * The entry point of {@code mvn -Pbenchmark verify}: the MOT benchmark ({@link MotBenchmark}), or with
 * {@code -Dbench.timing=true} the running-time experiment ({@link TimingBenchmark}) instead.
 */
public final class BenchmarkMain {
    private BenchmarkMain() {}

    public static void main(String[] args) {
        if (Boolean.parseBoolean(MotBenchmark.prop("bench.timing", "false"))) {
            TimingBenchmark.main(args);
        } else {
            MotBenchmark.main(args);
        }
    }
}
