package org.visitortracker.store;

import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.PathPoint;
import org.visitortracker.core.model.Prediction;
import org.visitortracker.core.model.VisitorEvent;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.sql.Timestamp;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * The embedded H2 store of visitors (with histograms), path points, events, predictions and runs
 * (schema in docs/store.md). Callers never wait for the disk: writes are queued and one writer
 * thread commits them in batched transactions, so an agent's thread is never blocked on I/O.
 * {@link #flush()} returns a future completed once everything queued before it is committed.
 * H2 runs embedded, file-based, with no TCP server and no web console.
 */
public final class VisitorStore implements AutoCloseable {
    private static final int BATCH = 500;

    private final Connection conn;
    private final long runId;
    private final BlockingQueue<Op> queue = new LinkedBlockingQueue<>();
    private final Thread writer;
    private volatile Throwable failure;
    private volatile boolean closed;

    private sealed interface Op permits Write, Barrier, Stop {}
    private record Write(String sql, Object[] args) implements Op {}
    private record Barrier(CompletableFuture<Void> done) implements Op {}
    private record Stop() implements Op {}

    private VisitorStore(Connection conn, long runId) {
        this.conn = conn;
        this.runId = runId;
        this.writer = new Thread(this::writeLoop, "h2-store-writer");
        writer.setDaemon(true);
        writer.start();
    }

    /** Opens (creating if needed) {@code <dir>/store.mv.db} and starts a run. */
    public static VisitorStore open(Path dir, String source, String sequenceName, String configText) {
        try {
            java.nio.file.Files.createDirectories(dir);
            String url = "jdbc:h2:file:" + dir.toAbsolutePath().resolve("store") + ";AUTO_SERVER=FALSE;DB_CLOSE_ON_EXIT=FALSE";
            Connection c = DriverManager.getConnection(url, "sa", "");
            createSchema(c);
            long id;
            try (PreparedStatement ps = c.prepareStatement(
                    "INSERT INTO runs(started_at, status, source, sequence_name, config) VALUES (?, 'RUNNING', ?, ?, ?)",
                    Statement.RETURN_GENERATED_KEYS)) {
                ps.setTimestamp(1, Timestamp.from(Instant.now()));
                ps.setString(2, source);
                ps.setString(3, sequenceName);
                ps.setString(4, configText);
                ps.executeUpdate();
                try (ResultSet rs = ps.getGeneratedKeys()) {
                    rs.next();
                    id = rs.getLong(1);
                }
            }
            c.setAutoCommit(false);
            return new VisitorStore(c, id);
        } catch (SQLException | java.io.IOException e) {
            throw new IllegalStateException("cannot open H2 store in " + dir + ": " + e.getMessage(), e);
        }
    }

    static void createSchema(Connection c) throws SQLException {
        try (Statement s = c.createStatement()) {
            s.execute("""
                CREATE TABLE IF NOT EXISTS runs(
                  id BIGINT AUTO_INCREMENT PRIMARY KEY, started_at TIMESTAMP NOT NULL, finished_at TIMESTAMP,
                  status VARCHAR(16) NOT NULL, source VARCHAR(1024), sequence_name VARCHAR(256),
                  config CLOB, frames INT, message VARCHAR(4096))""");
            s.execute("""
                CREATE TABLE IF NOT EXISTS visitors(
                  run_id BIGINT NOT NULL, visitor_id INT NOT NULL, first_frame INT NOT NULL, last_frame INT NOT NULL,
                  histogram_bins INT, histogram VARBINARY(65536),
                  PRIMARY KEY(run_id, visitor_id), FOREIGN KEY(run_id) REFERENCES runs(id))""");
            s.execute("""
                CREATE TABLE IF NOT EXISTS path_points(
                  run_id BIGINT NOT NULL, visitor_id INT NOT NULL, frame INT NOT NULL,
                  image_x DOUBLE PRECISION, image_y DOUBLE PRECISION, ground_x DOUBLE PRECISION, ground_y DOUBLE PRECISION,
                  speed DOUBLE PRECISION, direction DOUBLE PRECISION, depth DOUBLE PRECISION,
                  PRIMARY KEY(run_id, visitor_id, frame), FOREIGN KEY(run_id) REFERENCES runs(id))""");
            s.execute("""
                CREATE TABLE IF NOT EXISTS events(
                  id BIGINT AUTO_INCREMENT PRIMARY KEY, run_id BIGINT NOT NULL, visitor_id INT NOT NULL, frame INT NOT NULL,
                  type VARCHAR(16) NOT NULL, "VALUE" DOUBLE PRECISION, detail VARCHAR(1024),
                  FOREIGN KEY(run_id) REFERENCES runs(id))""");
            s.execute("""
                CREATE TABLE IF NOT EXISTS predictions(
                  run_id BIGINT NOT NULL, visitor_id INT NOT NULL, frame INT NOT NULL, horizon INT NOT NULL,
                  x DOUBLE PRECISION, y DOUBLE PRECISION,
                  PRIMARY KEY(run_id, visitor_id, frame, horizon), FOREIGN KEY(run_id) REFERENCES runs(id))""");
            s.execute("CREATE INDEX IF NOT EXISTS events_run_type ON events(run_id, type)");
        }
    }

    public long runId() {
        return runId;
    }

    private void enqueue(String sql, Object... args) {
        if (closed) throw new IllegalStateException("store is closed");
        queue.add(new Write(sql, args));
    }

    /**
     * Registers a visitor, or updates its last frame; a null histogram keeps the stored one (a departure
     * knows no new appearance), and the first frame never moves later.
     */
    public void upsertVisitor(int visitorId, int firstFrame, int lastFrame, ColorHistogram histogram) {
        enqueue("MERGE INTO visitors(run_id, visitor_id, first_frame, last_frame, histogram_bins, histogram) KEY(run_id, visitor_id) "
                        + "VALUES (?, ?, LEAST(?, COALESCE((SELECT first_frame FROM visitors WHERE run_id = ? AND visitor_id = ?), ?)), ?, "
                        + "COALESCE(?, (SELECT histogram_bins FROM visitors WHERE run_id = ? AND visitor_id = ?)), "
                        + "COALESCE(?, (SELECT histogram FROM visitors WHERE run_id = ? AND visitor_id = ?)))",
                runId, visitorId, firstFrame, runId, visitorId, firstFrame, lastFrame,
                histogram == null ? null : histogram.size(), runId, visitorId,
                histogram == null ? null : encode(histogram), runId, visitorId);
    }

    public void addPathPoint(PathPoint p) {
        enqueue("MERGE INTO path_points(run_id, visitor_id, frame, image_x, image_y, ground_x, ground_y, speed, direction, depth) "
                        + "KEY(run_id, visitor_id, frame) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                runId, p.visitorId(), p.frame(), p.imageX(), p.imageY(), nullIfNaN(p.groundX()), nullIfNaN(p.groundY()),
                nullIfNaN(p.speed()), nullIfNaN(p.direction()), finiteOrNull(p.depth()));
    }

    public void addEvent(VisitorEvent e) {
        enqueue("INSERT INTO events(run_id, visitor_id, frame, type, \"VALUE\", detail) VALUES (?, ?, ?, ?, ?, ?)",
                runId, e.visitorId(), e.frame(), e.type().name(), nullIfNaN(e.value()), e.detail());
    }

    public void addPrediction(Prediction p) {
        enqueue("MERGE INTO predictions(run_id, visitor_id, frame, horizon, x, y) KEY(run_id, visitor_id, frame, horizon) VALUES (?, ?, ?, ?, ?, ?)",
                runId, p.visitorId(), p.frame(), p.horizon(), p.x(), p.y());
    }

    /** Completes when every write queued before this call is committed (or fails with the writer's error). */
    public CompletableFuture<Void> flush() {
        CompletableFuture<Void> f = new CompletableFuture<>();
        if (failure != null) {
            f.completeExceptionally(failure);
        } else {
            queue.add(new Barrier(f));
        }
        return f;
    }

    /** Marks the run finished or failed, flushes and closes. */
    public void finishRun(boolean ok, int frames, String message) {
        enqueue("UPDATE runs SET finished_at = ?, status = ?, frames = ?, message = ? WHERE id = ?",
                Timestamp.from(Instant.now()), ok ? "FINISHED" : "FAILED", frames, message, runId);
        flush().join();
    }

    private void writeLoop() {
        List<Op> batch = new ArrayList<>();
        try {
            while (true) {
                Op first = queue.poll(1, TimeUnit.SECONDS);
                if (first == null) continue;
                batch.add(first);
                queue.drainTo(batch, BATCH - 1);
                boolean stop = false;
                List<CompletableFuture<Void>> barriers = new ArrayList<>();
                for (Op op : batch) {
                    if (op instanceof Write w) {
                        if (failure == null) execute(w);
                    } else if (op instanceof Barrier b) {
                        barriers.add(b.done());
                    } else {
                        stop = true;
                    }
                }
                if (failure == null) {
                    try {
                        conn.commit();
                    } catch (SQLException e) {
                        failure = e;
                    }
                }
                for (CompletableFuture<Void> b : barriers) {
                    if (failure == null) b.complete(null); else b.completeExceptionally(failure);
                }
                batch.clear();
                if (stop) return;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void execute(Write w) {
        try (PreparedStatement ps = conn.prepareStatement(w.sql())) {
            for (int i = 0; i < w.args().length; i++) ps.setObject(i + 1, w.args()[i]);
            ps.executeUpdate();
        } catch (SQLException e) {
            failure = new IllegalStateException("H2 write failed: " + e.getMessage() + " [" + w.sql() + "]", e);
        }
    }

    /** The writer's error, if a write failed (the run is then reported failed). */
    public Throwable failure() {
        return failure;
    }

    @Override
    public void close() {
        if (closed) return;
        closed = true;
        queue.add(new Stop());
        try {
            writer.join(TimeUnit.MINUTES.toMillis(1));
            conn.close();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (SQLException e) {
            throw new IllegalStateException("closing H2 store: " + e.getMessage(), e);
        }
    }

    static byte[] encode(ColorHistogram h) {
        ByteBuffer b = ByteBuffer.allocate(4 * h.size()).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < h.size(); i++) b.putFloat(h.bin(i));
        return b.array();
    }

    public static ColorHistogram decode(byte[] bytes) {
        ByteBuffer b = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        float[] f = new float[bytes.length / 4];
        for (int i = 0; i < f.length; i++) f[i] = b.getFloat();
        return new ColorHistogram(f);
    }

    private static Double nullIfNaN(double d) {
        return Double.isNaN(d) ? null : d;
    }

    private static Double finiteOrNull(double d) {
        return Double.isFinite(d) ? d : null;
    }
}
