package org.visitortracker.bench;

/**
 * The entry point of {@code mvn -Pbenchmark verify}: the MOT benchmark ({@link MotBenchmark}), or with
 * {@code -Dbench.timing=true} the running-time experiment ({@link TimingBenchmark}) instead.
 */
public final class BenchmarkMain {
    private BenchmarkMain() {}

    /** A benchmark body: returns the exit code. */
    interface Body {
        int run();
    }

    /**
     * Runs a benchmark headless and exits with its code: 0 all runs succeeded, 1 a run failed (the report
     * names it), 2 bad options or unreadable input (one line on stderr).
     */
    static void exit(String label, Body body) {
        System.setProperty("java.awt.headless", "true");
        int code;
        try {
            code = body.run();
        } catch (IllegalArgumentException | java.io.UncheckedIOException e) {
            System.err.println(label + ": " + e.getMessage());
            code = 2;
        }
        System.exit(code);
    }

    public static void main(String[] args) {
        if (Boolean.parseBoolean(MotBenchmark.prop("bench.timing", "false"))) {
            TimingBenchmark.main(args);
        } else {
            MotBenchmark.main(args);
        }
    }
}
