package org.visitortracker.agents;

import org.visitortracker.core.analysis.DepthEstimator;
import org.visitortracker.core.analysis.GroundPoint;

/** The paper's depth agent: each visitor's distance from the camera, metres (see {@link DepthEstimator}). */
public class DepthAgent extends KinematicsAgent {
    private DepthEstimator depth;

    @Override
    protected String serviceType() { return Protocol.SVC_DEPTH; }

    @Override
    protected void onStart() {
        depth = ctx.factory().newDepthEstimator();
        super.onStart();
    }

    @Override
    protected String quantity() { return "depth"; }

    @Override
    protected double measure(GroundPoint p) { return depth.depth(p); }

    @Override
    protected void forget(int visitorId) {}
}
