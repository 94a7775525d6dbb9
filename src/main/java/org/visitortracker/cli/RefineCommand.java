package org.visitortracker.cli;

import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.track.TrackSmoother;
import org.visitortracker.core.track.TrackerConfig;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotFormatException;
import org.visitortracker.mot.MotRow;
import org.visitortracker.mot.SeqInfo;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Stream;

/**
 * {@code refine}: the offline refinement of {@code tracker.interpolate=true} (gap filling, then
 * {@link TrackSmoother}) applied to any tracker's MOTChallenge results, so that ours and another tracker
 * can be compared with the same post-processing. Each {@code <SEQ>.txt} of {@code --results-dir} takes its
 * frame rate from {@code <mot-root>/<SEQ>/seqinfo.ini}. Exit codes as {@link ScoreCommand}'s.
 */
@Command(name = "refine", mixinStandardHelpOptions = true,
        description = "Offline refinement of MOTChallenge results: fill short gaps of each id, then smooth its boxes.")
public class RefineCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--mot-root", required = true, paramLabel = "DIR", description = "MOT root with <SEQ>/seqinfo.ini (frame rates).")
    Path motRoot;

    @Option(names = "--results-dir", required = true, paramLabel = "DIR", description = "Folder with <SEQ>.txt result files.")
    Path resultsDir;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Folder for the refined <SEQ>.txt files.")
    Path out;

    @Option(names = "--max-gap-seconds", paramLabel = "S", description = "Longest gap filled (default: tracker.interpolate-max-gap-seconds, ${DEFAULT-VALUE}).")
    double maxGapSeconds = TrackerConfig.defaults().interpolateMaxGapSeconds();

    @Option(names = "--smooth-seconds", paramLabel = "S", description = "Smoothing kernel's sigma, 0 = none (default: tracker.smooth-seconds, ${DEFAULT-VALUE}).")
    double smoothSeconds = TrackerConfig.defaults().smoothSeconds();

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        if (!(maxGapSeconds >= 0) || !(smoothSeconds >= 0)) {
            err.println("refine: --max-gap-seconds and --smooth-seconds must be >= 0");
            err.flush();
            return ScoreCommand.EXIT_BAD_INPUT;
        }
        try {
            List<Path> files;
            try (Stream<Path> s = Files.list(resultsDir)) {
                files = s.filter(p -> p.getFileName().toString().endsWith(".txt")).sorted().toList();
            }
            Files.createDirectories(out);
            int done = 0;
            for (Path f : files) {
                String seq = f.getFileName().toString().replaceFirst("\\.txt$", "");
                Path ini = motRoot.resolve(seq).resolve("seqinfo.ini");
                if (!Files.isRegularFile(ini)) {
                    err.println("refine: skipped " + f.getFileName() + ": no " + ini);
                    continue;
                }
                double fps = SeqInfo.read(ini).frameRate();
                List<TrackedObject> rows = new ArrayList<>();
                for (MotRow r : MotFile.read(f)) rows.add(new TrackedObject(r.frame(), r.id(), r.box(), r.conf()));
                MotFile.writeResults(out.resolve(f.getFileName()),
                        TrackSmoother.fillAndSmooth(rows, TrackerConfig.frames(maxGapSeconds, fps), smoothSeconds * fps));
                done++;
            }
            err.println("refine: " + done + " files written to " + out);
            err.flush();
            return ScoreCommand.EXIT_OK;
        } catch (MotFormatException | UncheckedIOException | IOException e) {
            err.println("refine: " + e.getMessage());
            err.flush();
            return ScoreCommand.EXIT_BAD_INPUT;
        }
    }
}
