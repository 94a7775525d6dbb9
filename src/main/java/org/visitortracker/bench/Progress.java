package org.visitortracker.bench;

import me.tongfei.progressbar.DelegatingProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * The benchmarks' progress bar. On a terminal it redraws in place; under Maven or in a log (no console) it
 * prints a line every 15 s instead of flooding the log with carriage returns.
 */
final class Progress {
    private Progress() {}

    static ProgressBar bar(String task, long total) {
        boolean terminal = System.console() != null;
        ProgressBarBuilder b = new ProgressBarBuilder()
                .setTaskName(task)
                .setInitialMax(Math.max(1, total))
                .setUnit(" frames", 1)
                .setStyle(ProgressBarStyle.ASCII)
                .setUpdateIntervalMillis(terminal ? 500 : 15_000);
        // On a terminal the builder's own consumer fits the bar to the terminal's width.
        if (!terminal) b.setConsumer(new DelegatingProgressBarConsumer(System.err::println, 130));
        return b.build();
    }
}
