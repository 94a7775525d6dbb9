package org.visitortracker.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;
import picocli.CommandLine;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class RefineCommandTest {
    @TempDir
    Path tmp;

    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new RefineCommand());
        cl.setOut(new PrintWriter(new StringWriter()));
        cl.setErr(new PrintWriter(err));
        return cl.execute(args);
    }

    /** A MOT root with one 10 fps sequence and a results folder: one id walking, frames 4-5 missing. */
    private Path results() throws Exception {
        Path seq = Files.createDirectories(tmp.resolve("root/SEQ"));
        Files.writeString(seq.resolve("seqinfo.ini"), "[Sequence]\nname=SEQ\nimDir=img1\nframeRate=10\nseqLength=20\n"
                + "imWidth=640\nimHeight=480\nimExt=.jpg\n");
        StringBuilder sb = new StringBuilder();
        for (int f = 1; f <= 20; f++) {
            if (f == 4 || f == 5) continue;
            double wobble = f % 2 == 0 ? 2 : -2; // a detector's jitter around a straight walk
            sb.append(String.format(Locale.ROOT, "%d,3,%.2f,50,40,100,0.9,-1,-1,-1%n", f, 10.0 * f + wobble));
        }
        Path res = Files.createDirectories(tmp.resolve("res"));
        Files.writeString(res.resolve("SEQ.txt"), sb.toString());
        return res;
    }

    @Test
    void fillsTheGapAndSmoothsTowardsTheWalk() throws Exception {
        Path res = results();
        int rc = run("--mot-root", tmp.resolve("root").toString(), "--results-dir", res.toString(), "--out", tmp.resolve("out").toString());
        assertEquals(0, rc, err.toString());
        List<MotRow> rows = MotFile.read(tmp.resolve("out/SEQ.txt"));
        assertEquals(20, rows.size(), "18 rows and the 2 missing frames");
        double before = 2, worst = 0;
        for (MotRow r : rows) {
            assertEquals(3, r.id());
            if (r.frame() > 2 && r.frame() < 19) worst = Math.max(worst, Math.abs(r.box().x() - 10.0 * r.frame()));
        }
        assertTrue(worst < before / 2, "inside the run the jitter is mostly gone: " + worst);
    }

    @Test
    void noSmoothingAndNoFillingGiveTheInputBack() throws Exception {
        Path res = results();
        int rc = run("--mot-root", tmp.resolve("root").toString(), "--results-dir", res.toString(), "--out", tmp.resolve("out").toString(),
                "--max-gap-seconds", "0", "--smooth-seconds", "0");
        assertEquals(0, rc, err.toString());
        assertEquals(MotFile.read(res.resolve("SEQ.txt")), MotFile.read(tmp.resolve("out/SEQ.txt")));
    }

    @Test
    void aBadLineOrAMissingSequenceIsReported() throws Exception {
        Path res = results();
        Files.writeString(res.resolve("OTHER.txt"), "1,1,0,0,10,10,1,-1,-1,-1\n");
        int rc = run("--mot-root", tmp.resolve("root").toString(), "--results-dir", res.toString(), "--out", tmp.resolve("out").toString());
        assertEquals(0, rc, err.toString());
        assertTrue(err.toString().contains("skipped OTHER.txt"), err.toString());
        Files.writeString(res.resolve("SEQ.txt"), "1,1,zero,0,10,10,1,-1,-1,-1\n");
        assertEquals(2, run("--mot-root", tmp.resolve("root").toString(), "--results-dir", res.toString(), "--out", tmp.resolve("out").toString()));
        assertTrue(err.toString().contains("SEQ.txt"), err.toString());
        assertEquals(2, run("--mot-root", tmp.resolve("root").toString(), "--results-dir", res.toString(), "--out", tmp.resolve("out").toString(),
                "--smooth-seconds", "-1"));
    }
}
