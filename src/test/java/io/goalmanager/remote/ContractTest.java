package io.goalmanager.remote;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.db.ComponentScanner;
import io.goalmanager.db.PrimitiveEntry;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.goal.ActionStatus;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.remote.proto.ActionSpec;
import io.goalmanager.remote.proto.CallResult;
import io.goalmanager.remote.proto.CallStatus;
import io.goalmanager.remote.proto.ComponentMessage;
import io.goalmanager.remote.proto.ComponentsGrpc;
import io.goalmanager.remote.proto.EffectSpec;
import io.goalmanager.remote.proto.Hello;
import io.goalmanager.remote.proto.ManagerMessage;
import io.goalmanager.remote.proto.RoleSpec;
import io.goalmanager.remote.proto.Value;
import io.goalmanager.testsupport.LogCapture;
import io.grpc.ManagedChannel;
import io.grpc.Status;
import io.grpc.netty.shaded.io.grpc.netty.NettyChannelBuilder;
import io.grpc.stub.StreamObserver;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The contract seen from a component written without this project's client (as another language
 * would): a bare gRPC stream, the Hello, Invoke and CallResult; bad announcements are refused with
 * a precise status; values and announcements survive the round trip; a component that attaches
 * again replaces its older stream; the client re-attaches after the Goal Manager went away.
 */
class ContractTest {
    private GoalManagerImpl gm;
    private ManagedChannel channel;

    @BeforeEach
    void start() {
        gm = GoalManagerImpl.builder().grpcPort(0).planner("none").build();
        channel = NettyChannelBuilder.forAddress("127.0.0.1", gm.getRemoteServer().getPort()).usePlaintext().build();
    }

    @AfterEach
    void stop() throws InterruptedException {
        channel.shutdownNow().awaitTermination(5, TimeUnit.SECONDS);
        gm.close();
    }

    /** A stream of the contract driven by hand. */
    private final class Bare implements StreamObserver<ManagerMessage> {
        final BlockingQueue<ManagerMessage> received = new LinkedBlockingQueue<>();
        final BlockingQueue<Status> ended = new LinkedBlockingQueue<>();
        final StreamObserver<ComponentMessage> out = ComponentsGrpc.newStub(channel).attach(this);

        @Override
        public void onNext(ManagerMessage m) {
            received.add(m);
        }

        @Override
        public void onError(Throwable t) {
            ended.add(Status.fromThrowable(t));
        }

        @Override
        public void onCompleted() {
            ended.add(Status.OK);
        }

        ManagerMessage next() throws InterruptedException {
            ManagerMessage m = received.poll(10, TimeUnit.SECONDS);
            assertThat(m).as("a message from the Goal Manager").isNotNull();
            return m;
        }

        Status end() throws InterruptedException {
            Status s = ended.poll(10, TimeUnit.SECONDS);
            assertThat(s).as("the stream's end").isNotNull();
            return s;
        }
    }

    private static ActionSpec.Builder action(String name, String... inputs) {
        ActionSpec.Builder b = ActionSpec.newBuilder().setName(name);
        for (String i : inputs) {
            b.addInputs(RoleSpec.newBuilder().setName(i).setType("java.lang.String"));
        }
        return b;
    }

    private static ComponentMessage hello(String component, ActionSpec.Builder... actions) {
        Hello.Builder h = Hello.newBuilder().setProtocol(1).setComponent(component);
        for (ActionSpec.Builder a : actions) {
            h.addActions(a);
        }
        return ComponentMessage.newBuilder().setHello(h).build();
    }

    @Test
    void aComponentInAnyLanguageSpeaksTheContractMessageByMessage() throws Exception {
        Bare c = new Bare();
        c.out.onNext(hello("py-arm", action("say", "?text").addReturns(RoleSpec.newBuilder().setName("?said")
                .setType("java.lang.String")).addEffects(EffectSpec.newBuilder().setPredicate("said(?actor,?text)"))));
        assertThat(c.next().getWelcome().getAgentName()).isEqualTo("self");
        ActionEntry e = gm.getActionDatabase().getEntries("say").get(0);
        assertThat(e.getSource()).isEqualTo("remote:py-arm");
        assertThat(e.isPrimitive()).isTrue();

        long id = gm.submitGoal("say(self,hello)");
        ManagerMessage m = c.next();
        assertThat(m.getInvoke().getName()).isEqualTo("say");
        assertThat(m.getInvoke().getAction()).isZero();
        assertThat(m.getInvoke().getActor().getTerm()).isEqualTo("self");
        assertThat(m.getInvoke().getArgsList()).containsExactly(Value.newBuilder().setText("hello").build());
        assertThat(m.getInvoke().getGoal()).isEqualTo(id);
        c.out.onNext(ComponentMessage.newBuilder().setResult(CallResult.newBuilder().setCall(m.getInvoke().getCall())
                .setValue(Value.newBuilder().setText("hello!"))).build());
        assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getStateMachine().holds("said(self,hello)")).isTrue();

        // a simulated goal does not call it: its effects are assumed
        long simulated = gm.submitGoal("say(self,dream)", io.goalmanager.goal.ExecutionType.SIMULATE);
        assertThat(gm.joinOnGoal(simulated, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        assertThat(gm.getGoal(simulated).getState().holds("said(self,dream)")).isTrue();
        assertThat(c.received).isEmpty();

        // a failure status and condition of the component's own
        long failing = gm.submitGoal("say(self,bye)");
        long call = c.next().getInvoke().getCall();
        c.out.onNext(ComponentMessage.newBuilder().setResult(CallResult.newBuilder().setCall(call)
                .setStatus(CallStatus.STATUS_FAIL_PRECONDITIONS).setFailCondition("not(awake(speaker))")).build());
        assertThat(gm.joinOnGoal(failing, 10_000)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(failing)).isEqualTo(ActionStatus.FAIL_PRECONDITIONS);
        assertThat(gm.getGoal(failing).getFailCondition()).hasToString("not(awake(speaker))");

        // a cancel of the goal reaches the component as CancelCall of that call
        long cancelled = gm.submitGoal("say(self,later)");
        long pending = c.next().getInvoke().getCall();
        gm.cancelGoal(cancelled);
        assertThat(c.next().getCancel().getCall()).isEqualTo(pending);
        assertThat(gm.joinOnGoal(cancelled, 10_000)).isEqualTo(GoalStatus.CANCELED);

        // half-closing the stream detaches: the actions leave
        c.out.onCompleted();
        assertThat(c.end().isOk()).isTrue();
        assertThat(gm.getActionDatabase().hasName("say")).isFalse();
    }

    @Test
    void aBadAnnouncementIsRefusedWithWhatIsWrongAndNothingIsAdded() throws Exception {
        try (LogCapture log = LogCapture.of(ComponentSession.class)) {
            Bare c = new Bare();
            c.out.onNext(hello("broken", action("fine"), action("grab", "?x")
                    .addEffects(EffectSpec.newBuilder().setPredicate("holding(?x"))));
            Status s = c.end();
            assertThat(s.getCode()).isEqualTo(Status.Code.INVALID_ARGUMENT);
            assertThat(s.getDescription()).startsWith("component broken: action #1 grab: effect \"holding(?x\" does not parse");
            assertThat(gm.getActionDatabase().hasName("fine")).isFalse();

            Bare role = new Bare();
            role.out.onNext(hello("roles", action("grab", "x")));
            assertThat(role.end().getDescription()).contains("action #0 grab: role names are ?identifier, got \"x\"");

            Bare version = new Bare();
            version.out.onNext(ComponentMessage.newBuilder().setHello(Hello.newBuilder().setProtocol(7).setComponent("future")).build());
            Status v = version.end();
            assertThat(v.getCode()).isEqualTo(Status.Code.FAILED_PRECONDITION);
            assertThat(v.getDescription()).contains("protocol 1");

            Bare first = new Bare();
            first.out.onNext(ComponentMessage.newBuilder().setResult(CallResult.newBuilder().setCall(1)).build());
            assertThat(first.end().getDescription()).isEqualTo("the first message must be a Hello");
            // each refusal is logged, with the component and the peer
            List<String> lines = log.awaitMessages(4, 5_000);
            assertThat(lines).hasSize(4).allMatch(l -> l.startsWith("WARN refused component "));
            assertThat(lines.get(0)).contains("component broken from /127.0.0.1:").contains("does not parse");
            assertThat(lines.get(3)).endsWith("the first message must be a Hello");
        }
    }

    @Test
    void aComponentOfAnAgentGivesPrimitivesOnlyThatAgentUses() throws Exception {
        Bare arm = new Bare();
        arm.out.onNext(ComponentMessage.newBuilder().setHello(Hello.newBuilder().setProtocol(1).setComponent("arm")
                .setAgent("robot1").addActions(action("wave"))).build());
        arm.next();
        assertThat(gm.getActionDatabase().getEntries("wave").get(0).getAgent()).isEqualTo("robot1");
        long mine = gm.submitGoal("wave(robot1)");
        ManagerMessage m = arm.next();
        assertThat(m.getInvoke().getActor().getTerm()).isEqualTo("robot1");
        arm.out.onNext(ComponentMessage.newBuilder().setResult(CallResult.newBuilder().setCall(m.getInvoke().getCall())).build());
        assertThat(gm.joinOnGoal(mine, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        long other = gm.submitGoal("wave(self)");
        assertThat(gm.joinOnGoal(other, 10_000)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getActionStatus(other)).isEqualTo(ActionStatus.FAIL_NOTFOUND);
    }

    @Test
    void aComponentThatAttachesAgainReplacesItsOlderStream() throws Exception {
        Bare older = new Bare();
        older.out.onNext(hello("arm", action("wave")));
        older.next();
        long id = gm.submitGoal("wave(self)");
        older.next(); // the call is on the older stream
        Bare newer = new Bare();
        newer.out.onNext(hello("arm", action("wave")));
        newer.next();
        assertThat(older.end().getCode()).isEqualTo(Status.Code.ALREADY_EXISTS);
        assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.FAILED);
        assertThat(gm.getGoal(id).getFailCondition()).hasToString("componentLost(arm)");
        assertThat(gm.getActionDatabase().getEntries("wave")).hasSize(1);
        assertThat(gm.getRemoteServer().getComponents()).hasSize(1);
    }

    @Test
    void theClientAttachesAgainWhenTheGoalManagerComesBack() throws Exception {
        int port = gm.getRemoteServer().getPort();
        RemoteRobot robot = new RemoteRobot(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        try (RemoteComponent rc = RemoteComponent.builder("localhost:" + port, robot)
                .backoff(Duration.ofMillis(20), Duration.ofMillis(200)).attach()) {
            assertThat(rc.awaitAttached(20, TimeUnit.SECONDS)).isTrue();
            // the Goal Manager ends the stream: attached again at once
            assertThat(gm.getRemoteServer().detach(RemoteRobot.class.getName(), null)).isTrue();
            awaitAttachments(rc, 2);
            // the Goal Manager goes away and a new one starts on the same port
            gm.close();
            gm = GoalManagerImpl.builder().grpc(RemoteConfig.builder().port(port).build()).planner("none").build();
            awaitAttachments(rc, 3);
            assertThat(gm.joinOnGoal(gm.submitGoal("twice(self,5)"), 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
        }
    }

    private static void awaitAttachments(RemoteComponent rc, int n) throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (rc.getAttachments() < n || !rc.isAttached()) {
            assertThat(System.nanoTime()).as("attached " + n + " times").isLessThan(deadline);
            Thread.sleep(10);
        }
    }

    @Test
    void announcementsAndValuesSurviveTheRoundTrip() {
        RemoteRobot robot = new RemoteRobot(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
        for (PrimitiveEntry e : ComponentScanner.scan(robot, "robot1").entries()) {
            ActionSpec spec = ActionSpecs.describe(e, false);
            List<String> warnings = new ArrayList<>();
            PrimitiveEntry back = ActionSpecs.entry(spec, 0, "remote:x", "robot1", (g, a, args) -> null, warnings);
            assertThat(warnings).isEmpty();
            assertThat(back.getName()).isEqualTo(e.getName());
            assertThat(back.getInputs()).isEqualTo(e.getInputs());
            assertThat(back.getReturns()).isEqualTo(e.getReturns());
            assertThat(back.getConditions()).isEqualTo(e.getConditions());
            assertThat(back.getEffects()).isEqualTo(e.getEffects());
            assertThat(back.getObserves()).isEqualTo(e.getObserves());
            assertThat(back.isObserver()).isEqualTo(e.isObserver());
            assertThat(back.getAgent()).isEqualTo("robot1");
        }
        Predicate at = Fol.parsePredicate("at(self,\"the kitchen\")");
        List<Object> values = List.of("text", 7, 1L << 40, 2.5, true, new Symbol("mug"), at,
                List.of(1, "two", new Symbol("three")), Map.of("k", 1));
        for (Object v : values) {
            assertThat(WireValues.decode(WireValues.encode(v))).as(String.valueOf(v)).isEqualTo(v);
        }
        assertThat(WireValues.decode(Value.getDefaultInstance())).isNull();
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> WireValues.encode(new Object()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("cannot be sent to another process");
    }
}
