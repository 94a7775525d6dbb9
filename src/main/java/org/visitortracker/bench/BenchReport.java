package org.visitortracker.bench;

import java.util.List;
import java.util.Map;

/**
 * Everything {@link ReportWriter} writes: the runs of every configuration (in report order), what each
 * configuration is, the threshold sweep and free-text notes (what was not scored and why).
 *
 * @param configs    configuration name to a one-line description, in report order
 * @param thresholdNotes per method of the sweep, what the sweep showed beyond the numbers (may be empty)
 */
public record BenchReport(String generated, Map<String, Object> machine, Map<String, Object> options,
                          Map<String, String> configs, List<RunResult> runs, List<SweepPoint> sweep,
                          Map<String, String> thresholdNotes, List<String> notes) {
    public BenchReport {
        runs = List.copyOf(runs);
        sweep = List.copyOf(sweep);
        notes = List.copyOf(notes);
    }

    /** The runs of one configuration, in run order. */
    public List<RunResult> runsOf(String config) {
        return runs.stream().filter(r -> r.config().equals(config)).toList();
    }
}
