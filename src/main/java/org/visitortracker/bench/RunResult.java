package org.visitortracker.bench;

import org.visitortracker.metrics.MotMetrics;

import java.nio.file.Path;
import java.util.Map;

/**
 * One tracker run on one sequence: what was run ({@code config}, {@code mode} = public or video, the settings
 * that differ from the base configuration), how long it took, and its scores ({@code metrics} null when the
 * sequence has no public ground truth or the run failed; {@code error} non-null when it failed).
 */
public record RunResult(String config, String sequence, String mode, Map<String, String> settings, int frames,
                        double seconds, MotMetrics metrics, Path resultsFile, String error) {

    public RunResult {
        settings = Map.copyOf(settings);
    }

    public boolean failed() { return error != null; }

    public boolean scored() { return metrics != null; }

    /** Frames per second of the whole run (decoding, detection, tracking), NaN when it did not run. */
    public double fps() {
        return seconds > 0 ? frames / seconds : Double.NaN;
    }

    public RunResult as(String otherConfig, Path otherResults) {
        return new RunResult(otherConfig, sequence, mode, settings, frames, seconds, metrics, otherResults, error);
    }
}
