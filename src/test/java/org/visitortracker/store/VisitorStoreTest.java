package org.visitortracker.store;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.PathPoint;
import org.visitortracker.core.model.Prediction;
import org.visitortracker.core.model.VisitorEvent;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;

import static org.junit.jupiter.api.Assertions.*;

class VisitorStoreTest {
    @TempDir
    Path dir;

    @Test
    void writesEveryKindOfRowAndMarksTheRun() throws Exception {
        ColorHistogram h = new ColorHistogram(new float[] {0.25f, 0.5f, 0.25f});
        long run;
        try (VisitorStore s = VisitorStore.open(dir, "test.avi", "seq", "cfg")) {
            run = s.runId();
            s.upsertVisitor(1, 5, 5, h);
            s.upsertVisitor(1, 9, 40, null); // departure: first frame kept, last frame updated
            for (int f = 5; f <= 40; f++) s.addPathPoint(new PathPoint(1, f, f, 2 * f, Double.NaN, 1, 1.2, Double.NaN, 7));
            s.addEvent(new VisitorEvent(EventType.ARRIVAL, 1, 5, 1, "arrived"));
            s.addEvent(new VisitorEvent(EventType.SPEED_ALARM, 1, 20, 3.1, "fast"));
            s.addPrediction(new Prediction(1, 10, 7, 3, 4));
            s.flush().get();
            s.finishRun(true, 40, null);
        }
        try (Connection c = DriverManager.getConnection("jdbc:h2:file:" + dir.resolve("store"), "sa", "")) {
            assertEquals("FINISHED", one(c, "SELECT status FROM runs WHERE id = " + run));
            assertEquals("40", one(c, "SELECT frames FROM runs WHERE id = " + run));
            assertEquals("5|40", one(c, "SELECT first_frame || '|' || last_frame FROM visitors WHERE run_id = " + run));
            try (ResultSet rs = c.createStatement().executeQuery("SELECT histogram FROM visitors WHERE visitor_id = 1")) {
                rs.next();
                assertEquals(h, VisitorStore.decode(rs.getBytes(1)));
            }
            assertEquals("36", one(c, "SELECT COUNT(*) FROM path_points WHERE run_id = " + run));
            assertNull(oneOrNull(c, "SELECT ground_x FROM path_points WHERE frame = 5"));
            assertEquals("2", one(c, "SELECT COUNT(*) FROM events WHERE run_id = " + run));
            assertEquals("1", one(c, "SELECT COUNT(*) FROM predictions WHERE run_id = " + run));
        }
    }

    @Test
    void runsAccumulateInOneStore() throws Exception {
        try (VisitorStore a = VisitorStore.open(dir, "a", "a", "")) { a.finishRun(false, 0, "boom"); }
        try (VisitorStore b = VisitorStore.open(dir, "b", "b", "")) { b.finishRun(true, 1, null); }
        try (Connection c = DriverManager.getConnection("jdbc:h2:file:" + dir.resolve("store"), "sa", "")) {
            assertEquals("FAILED,FINISHED", one(c, "SELECT LISTAGG(status, ',') WITHIN GROUP (ORDER BY id) FROM runs"));
        }
    }

    static String one(Connection c, String sql) throws Exception {
        String v = oneOrNull(c, sql);
        assertNotNull(v, sql);
        return v;
    }

    static String oneOrNull(Connection c, String sql) throws Exception {
        try (ResultSet rs = c.createStatement().executeQuery(sql)) {
            assertTrue(rs.next(), sql);
            return rs.getString(1);
        }
    }
}
