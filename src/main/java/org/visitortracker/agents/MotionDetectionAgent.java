package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.opencv.core.Mat;
import org.visitortracker.pipeline.FrameData;
import org.visitortracker.pipeline.PipelineFactory;
import org.visitortracker.pipeline.Stages;

import java.util.Map;
import java.util.Set;
import java.util.concurrent.Semaphore;

/**
 * The paper's motion-detection agent: reads frames from a video file, an image folder or a camera,
 * keeps the background model and hands each frame with its foreground mask to the control agent.
 * Reading and background subtraction run on a reader thread (I/O and heavy work stay off the agent
 * thread); frames reach the agent through O2A. Flow control: at most {@code CREDITS} frames are in
 * flight; the control agent returns a credit with {@code vt-frame-done}.
 */
public class MotionDetectionAgent extends VtAgent {
    static final int CREDITS = 4;

    private final Semaphore credits = new Semaphore(CREDITS);
    private Thread reader;
    private volatile boolean stopping;
    private int framesSent;
    private int reconnects;
    private long startNanos;

    private record EndOfStream(int reconnects) {}

    @Override
    protected String serviceType() { return Protocol.SVC_MOTION; }

    @Override
    protected Set<String> downstreamTypes() { return Set.of(Protocol.SVC_CONTROL); }

    @Override
    protected void onStart() {
        handle(Protocol.FRAME_DONE, m -> credits.release());
    }

    @Override
    protected void onPeersReady() {
        startNanos = System.nanoTime();
        reader = new Thread(this::readLoop, getLocalName() + "-reader");
        reader.setDaemon(true);
        reader.start();
    }

    private void readLoop() {
        PipelineFactory f = ctx.factory();
        int max = f.maxFrames();
        try (Stages.FrameReader frames = f.openFrames(); Stages.MotionStage motion = f.newMotionStage()) {
            Mat bgr = frames == null ? null : new Mat(); // no native OpenCV needed for boxes alone
            for (int k = 1; !stopping && (max <= 0 || k <= max); k++) {
                FrameData data;
                if (frames == null) {
                    data = FrameData.withoutPixels(k, f.width(), f.height());
                } else {
                    if (!frames.next(bgr)) break;
                    data = motion.process(k, bgr);
                }
                credits.acquire();
                post(data);
            }
            post(new EndOfStream(frames == null ? 0 : frames.reconnects()));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException | Error e) {
            fail(e); // a dead reader thread would otherwise leave the run waiting for ever
        }
    }

    @Override
    protected void onO2A(Object o) {
        if (o instanceof FrameData d) {
            ACLMessage m = message(ACLMessage.INFORM, Protocol.FRAME, peer(Protocol.SVC_CONTROL));
            AclCodec.writeEnvelope(m, new Messages.FrameHeader(d.frame(), d.width(), d.height(), d.motionFraction()),
                    d.bgr(), d.mask());
            deliver(m);
            framesSent++;
        } else if (o instanceof EndOfStream e) {
            reconnects = e.reconnects();
            endNow();
        }
    }

    @Override
    protected Map<String, Object> statistics() {
        double seconds = (System.nanoTime() - startNanos) / 1e9;
        return Map.of("frames", framesSent, "reconnects", reconnects, "read_seconds", seconds);
    }

    @Override
    protected void takeDown() {
        stopping = true;
        if (reader != null) reader.interrupt();
        super.takeDown();
    }
}
