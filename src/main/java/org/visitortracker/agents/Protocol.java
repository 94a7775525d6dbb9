package org.visitortracker.agents;

/**
 * Names of the Visitor Tracker protocol: DF service types and ACL ontologies. docs/protocol.md lists
 * every message (performative, content, sender, receivers). All contents are JSON (UTF-8) except
 * {@link #FRAME} and {@link #ASSOCIATE}, which carry pixels in a binary envelope (see {@link AclCodec}).
 */
public final class Protocol {
    private Protocol() {}

    /** Language written in every message we send. */
    public static final String LANGUAGE = "application/json";
    /** Prefix of every ontology of ours: messages without it (DF, AMS) are left to JADE's own protocols. */
    public static final String PREFIX = "vt-";

    // Service types registered in the DF, one per role (the paper's Table 1).
    public static final String SVC_MOTION = "vt-motion-detection";
    public static final String SVC_CONTROL = "vt-control";
    public static final String SVC_HISTOGRAM = "vt-histogram";
    public static final String SVC_SEARCH = "vt-search";
    public static final String SVC_POSITION = "vt-position";
    public static final String SVC_DIRECTION = "vt-direction";
    public static final String SVC_DEPTH = "vt-depth";
    public static final String SVC_SPEED = "vt-speed";
    public static final String SVC_COUNT = "vt-count";
    public static final String SVC_TRACKING = "vt-tracking";
    public static final String SVC_PREDICTION = "vt-behaviour-prediction";
    public static final String SVC_VISITOR = "vt-visitor";

    // Ontologies (message kinds).
    /** INFORM motion -> control: one frame with its foreground mask (binary envelope). */
    public static final String FRAME = "vt-frame";
    /** INFORM control -> motion: a frame is fully handled; one credit of flow control returned. */
    public static final String FRAME_DONE = "vt-frame-done";
    /** REQUEST control -> histogram: identify the objects of a frame; INFORM reply: the tracker update. */
    public static final String ASSOCIATE = "vt-associate";
    /** REQUEST histogram -> search: newly lost visitors and unidentified objects; INFORM reply: recoveries. */
    public static final String SEARCH = "vt-search";
    /** INFORM control -> position, count, tracking, prediction, visitor agents: a frame's tracked visitors and their arrivals/departures. */
    public static final String TRACKS = "vt-tracks";
    /** INFORM position -> direction, depth, speed, tracking, prediction: ground positions of a frame. */
    public static final String POSITIONS = "vt-positions";
    /** INFORM speed/direction/depth -> tracking: one kinematic quantity per visitor of a frame. */
    public static final String KINEMATICS = "vt-kinematics";
    /** INFORM speed -> control and subscribers: a visitor is faster than the limit. */
    public static final String ALARM = "vt-alarm";
    /** INFORM count -> subscribers: visitors present, arrivals, departures. */
    public static final String COUNT = "vt-count";
    /** INFORM tracking -> subscribers and the visitor's own agent: a visitor's new path point. */
    public static final String PATH = "vt-path";
    /** QUERY_REF anyone -> visitor agent; INFORM reply: the visitor's state. */
    public static final String VISITOR_STATE = "vt-visitor-state";
    /** REQUEST control -> visitor agent: the visitor left; the agent deletes itself. */
    public static final String DEPART = "vt-depart";
    /** INFORM upstream -> downstream: no more data will come (dataflow termination). */
    public static final String END = "vt-end";
    /** INFORM any agent -> control: this agent has flushed everything; content: its run statistics. */
    public static final String DONE = "vt-done";
}
