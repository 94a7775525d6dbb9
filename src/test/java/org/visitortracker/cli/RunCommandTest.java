package org.visitortracker.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/** The launcher's contract: outputs, exit codes, one clear line for bad input. */
class RunCommandTest {
    @TempDir
    Path out;

    record Result(int code, String err) {}

    static Result run(String... args) {
        PrintStream old = System.err;
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        System.setErr(new PrintStream(buf, true, StandardCharsets.UTF_8));
        try {
            return new Result(Main.execute(args), buf.toString(StandardCharsets.UTF_8));
        } finally {
            System.setErr(old);
        }
    }

    static Path seq(String name) {
        return Path.of(System.getProperty("mot.root", "../shared/mot15/train"), name);
    }

    @Test
    void detectionsAloneThroughTheAgentsLeaveTheThreeOutputs() throws Exception {
        Path s = seq("TUD-Campus");
        assumeTrue(Files.isDirectory(s), "MOT15 not found");
        Result r = run("run", "--detections", s.resolve("det/det.txt").toString(), "--seqinfo", s.resolve("seqinfo.ini").toString(),
                "--out", out.toString(), "--set", "platform.port=" + org.visitortracker.testing.Ports.free());
        assertEquals(0, r.code(), r.err());
        assertTrue(Files.size(out.resolve("TUD-Campus.txt")) > 0);
        assertTrue(Files.exists(out.resolve("store.mv.db")));
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        for (String k : new String[] {"frames", "seconds", "fps", "visitors_total", "visitors_present_max", "speed_alarms",
                "lost", "recovered", "reconnects", "status"}) {
            assertTrue(summary.has(k), "summary.json lacks " + k);
        }
        assertEquals("finished", summary.get("status").asText());
        assertEquals(71, summary.get("frames").asInt());
        assertTrue(r.err().lines().anyMatch(l -> l.startsWith("TUD-Campus: 71 frames")), r.err());
    }

    @Test
    void badInputExitsTwoWithOneLine() {
        Path s = seq("TUD-Campus");
        Result unknown = run("run", "--no-agents", "--out", out.toString(), "--set", "tracker.no-such-key=1");
        assertEquals(2, unknown.code());
        assertEquals(1, unknown.err().lines().count(), unknown.err());
        assertTrue(unknown.err().contains("tracker.no-such-key"), unknown.err());

        Result range = run("run", "--no-agents", "--out", out.toString(), "--set", "analysis.speed-limit=-1");
        assertEquals(2, range.code());
        assertTrue(range.err().contains("analysis.speed-limit") && range.err().contains("range"), range.err());

        Result missing = run("run", "--source", out.resolve("nope.avi").toString(), "--out", out.toString());
        assertEquals(2, missing.code());
        assertEquals("visitor-tracker: video file not found: " + out.resolve("nope.avi"), missing.err().strip());

        Result noSeqinfo = run("run", "--detections", s.resolve("det/det.txt").toString(), "--out", out.toString());
        assertEquals(2, noSeqinfo.code());
        assertTrue(noSeqinfo.err().contains("--seqinfo"), noSeqinfo.err());

        Result option = run("run", "--no-such-option");
        assertEquals(2, option.code());
        assertEquals(1, option.err().lines().count(), option.err());
    }

    @Test
    void malformedDetectionsNameTheFileAndLine() throws Exception {
        Path det = out.resolve("det.txt");
        Files.writeString(det, "1,-1,10,10,20,40,0.9,-1,-1,-1\n2,-1,ten,10,20,40,0.9,-1,-1,-1\n");
        Result r = run("run", "--detections", det.toString(), "--seqinfo", "src/test/resources/seqinfo-small.ini",
                "--out", out.toString(), "--no-agents");
        assertEquals(2, r.code());
        assertTrue(r.err().contains(det + ":2:"), r.err());
    }
}
