<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="plan">
  <BehaviorTree ID="plan">
    <Parallel name="plan" success_count="13" failure_count="1">
      <Sequence name="branch 1">
        <WaitForSteps name="after: nothing" steps="" />
        <Fallback name="1. (navigate kitchen microwave)">
          <AtomsHold name="already done?" atoms="(robot-at microwave) (not (robot-at kitchen))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(robot-at kitchen) (not (robot-at microwave))" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 60 s" msec="60000">
                <Navigate name="(navigate kitchen microwave)" from="kitchen" to="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 3">
        <WaitForSteps name="after: 1" steps="(navigate kitchen microwave)" />
        <Fallback name="3. (open microwave)">
          <AtomsHold name="already done?" atoms="(open microwave)" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(openable microwave) (not (open microwave)) (robot-at microwave) (hand-empty)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <Open name="(open microwave)" c="microwave" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(open microwave)" />
                <AtomsHold name="done after all?" atoms="(open microwave)" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 2">
        <WaitForSteps name="after: 1, 3" steps="(navigate kitchen microwave);(open microwave)" />
        <Fallback name="2. (switch-on microwave)">
          <AtomsHold name="already done?" atoms="(switched-on microwave)" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(switchable microwave) (not (switched-on microwave)) (robot-at microwave)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <SwitchOn name="(switch-on microwave)" a="microwave" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(switch-on microwave)" />
                <AtomsHold name="done after all?" atoms="(switched-on microwave)" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 4">
        <WaitForSteps name="after: 2, 3" steps="(switch-on microwave);(open microwave)" />
        <Fallback name="4. (navigate microwave counter)">
          <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at microwave))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(robot-at microwave) (not (robot-at counter))" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 60 s" msec="60000">
                <Navigate name="(navigate microwave counter)" from="microwave" to="counter" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 5">
        <WaitForSteps name="after: 4" steps="(navigate microwave counter)" />
        <Fallback name="5. (pick tomato counter)">
          <AtomsHold name="already done?" atoms="(holding tomato) (not (on tomato counter)) (not (hand-empty))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(on tomato counter) (robot-at counter) (hand-empty)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <Pick name="(pick tomato counter)" o="tomato" s="counter" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(pick tomato counter)" />
                <AtomsHold name="done after all?" atoms="(holding tomato) (not (on tomato counter)) (not (hand-empty))" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 6">
        <WaitForSteps name="after: 5" steps="(pick tomato counter)" />
        <Fallback name="6. (navigate counter microwave)">
          <AtomsHold name="already done?" atoms="(robot-at microwave) (not (robot-at counter))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at microwave))" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 60 s" msec="60000">
                <Navigate name="(navigate counter microwave)" from="counter" to="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 7">
        <WaitForSteps name="after: 6" steps="(navigate counter microwave)" />
        <Fallback name="7. (put-in tomato microwave)">
          <AtomsHold name="already done?" atoms="(in tomato microwave) (hand-empty) (not (holding tomato))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(holding tomato) (open microwave) (robot-at microwave)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <PutIn name="(put-in tomato microwave)" o="tomato" c="microwave" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(put-in tomato microwave)" />
                <AtomsHold name="done after all?" atoms="(in tomato microwave) (hand-empty) (not (holding tomato))" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 8">
        <WaitForSteps name="after: 7" steps="(put-in tomato microwave)" />
        <Fallback name="8. (close microwave)">
          <AtomsHold name="already done?" atoms="(not (open microwave))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(openable microwave) (open microwave) (robot-at microwave) (hand-empty)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <Close name="(close microwave)" c="microwave" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(close microwave)" />
                <AtomsHold name="done after all?" atoms="(not (open microwave))" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 9">
        <WaitForSteps name="after: 8" steps="(close microwave)" />
        <Fallback name="9. (heat tomato microwave)">
          <AtomsHold name="already done?" atoms="(hot tomato) (not (cold tomato)) (not (switched-on microwave))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(in tomato microwave) (heats microwave) (not (open microwave)) (switched-on microwave)" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 180 s" msec="180000">
                <Heat name="(heat tomato microwave)" o="tomato" c="microwave" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 10">
        <WaitForSteps name="after: 8" steps="(close microwave)" />
        <Fallback name="10. (navigate microwave counter)">
          <AtomsHold name="already done?" atoms="(robot-at counter) (not (robot-at microwave))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(robot-at microwave) (not (robot-at counter))" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 60 s" msec="60000">
                <Navigate name="(navigate microwave counter)" from="microwave" to="counter" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 11">
        <WaitForSteps name="after: 10" steps="(navigate microwave counter)" />
        <Fallback name="11. (pick red_cup counter)">
          <AtomsHold name="already done?" atoms="(holding red_cup) (not (on red_cup counter)) (not (hand-empty))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(on red_cup counter) (robot-at counter) (hand-empty)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <Pick name="(pick red_cup counter)" o="red_cup" s="counter" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(pick red_cup counter)" />
                <AtomsHold name="done after all?" atoms="(holding red_cup) (not (on red_cup counter)) (not (hand-empty))" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 12">
        <WaitForSteps name="after: 11" steps="(pick red_cup counter)" />
        <Fallback name="12. (navigate counter sink)">
          <AtomsHold name="already done?" atoms="(robot-at sink) (not (robot-at counter))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(robot-at counter) (not (robot-at sink))" />
            <RetryUntilSuccessful name="retry ×3" num_attempts="3">
              <Timeout name="within 60 s" msec="60000">
                <Navigate name="(navigate counter sink)" from="counter" to="sink" />
              </Timeout>
            </RetryUntilSuccessful>
          </Sequence>
        </Fallback>
      </Sequence>
      <Sequence name="branch 13">
        <WaitForSteps name="after: 12" steps="(navigate counter sink)" />
        <Fallback name="13. (put-in red_cup sink)">
          <AtomsHold name="already done?" atoms="(in red_cup sink) (hand-empty) (not (holding red_cup))" />
          <Sequence name="do">
            <AtomsHold name="preconditions hold?" atoms="(holding red_cup) (open sink) (robot-at sink)" />
            <Fallback name="act or recover">
              <RetryUntilSuccessful name="retry ×3" num_attempts="3">
                <Timeout name="within 90 s" msec="90000">
                  <PutIn name="(put-in red_cup sink)" o="red_cup" c="sink" />
                </Timeout>
              </RetryUntilSuccessful>
              <Sequence name="recover">
                <Recover name="back to a safe pose" action="(put-in red_cup sink)" />
                <AtomsHold name="done after all?" atoms="(in red_cup sink) (hand-empty) (not (holding red_cup))" />
              </Sequence>
            </Fallback>
          </Sequence>
        </Fallback>
      </Sequence>
    </Parallel>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="AtomsHold">
      <input_port name="atoms" type="std::string">PDDL literals that must all hold in the observed state</input_port>
    </Condition>
    <Action ID="Close">
      <input_port name="c" type="std::string">argument 1 of the PDDL action close</input_port>
    </Action>
    <Action ID="Heat">
      <input_port name="o" type="std::string">argument 1 of the PDDL action heat</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action heat</input_port>
    </Action>
    <Action ID="Navigate">
      <input_port name="from" type="std::string">argument 1 of the PDDL action navigate</input_port>
      <input_port name="to" type="std::string">argument 2 of the PDDL action navigate</input_port>
    </Action>
    <Action ID="Open">
      <input_port name="c" type="std::string">argument 1 of the PDDL action open</input_port>
    </Action>
    <Action ID="Pick">
      <input_port name="o" type="std::string">argument 1 of the PDDL action pick</input_port>
      <input_port name="s" type="std::string">argument 2 of the PDDL action pick</input_port>
    </Action>
    <Action ID="PutIn">
      <input_port name="o" type="std::string">argument 1 of the PDDL action put-in</input_port>
      <input_port name="c" type="std::string">argument 2 of the PDDL action put-in</input_port>
    </Action>
    <Action ID="Recover">
      <input_port name="action" type="std::string">the plan step that failed every attempt, in PDDL</input_port>
    </Action>
    <Action ID="SwitchOn">
      <input_port name="a" type="std::string">argument 1 of the PDDL action switch-on</input_port>
    </Action>
    <Action ID="WaitForSteps">
      <input_port name="steps" type="std::string">the plan steps that must have succeeded first, ';' between them; RUNNING until then</input_port>
    </Action>
  </TreeNodesModel>
</root>
