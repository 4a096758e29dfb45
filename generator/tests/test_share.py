"""Bodies of the same make share one generated step (share.py). That the shared code computes what
each body's own did is checked numerically against the generic engine (tests/test_generated.cpp:
the bundled trees, whose equal links share their steps); here, which steps are taken as equal."""

import unittest

from kanegen_gen import emit, share

from .helpers import FLEXIBLE_CHAIN, export_tool, have_tool


def _outward(k, name, extra=""):
    return ("template <class T>\nvoid outward%d(const MultibodyModel& mb_, const T* q, const EvalOptions& opt, "
            "DynamicsT<T>& out, const int k, Mat& Mk, Vec& gen) {\n"
            "  const auto %s_0 = kin.R_WB[%d](0, 1);\n"
            "  const BodyModel& bm = mb_.bodies[k];\n"
            "  const T t%s = %s_0*kin.u[%d]%s;\n"
            "  gen[0] = t%s;\n"
            "}\n") % (k, name, k, name, name, 3, extra, name)


def _inward(k, parent, name, extra=""):
    return ("template <class T>\nvoid inward%d(DynamicsT<T>& out, const int k, Mat& Mk, Vec& gen, Mat& Mkp, Vec& genp, "
            "const std::array<int, 1>& s) {\n"
            "  const T mc%s = ws.Mk%d(0, 0);\n"
            "  out.B(s[0], s[0]) = mc%s;\n"
            "  ws.Mk%d(0, 0) += mc%s * kin.Tm[%d](0, 0)%s;\n"
            "}\n") % (k, name, k, name, parent, name, k, extra)


def _calls(ks):
    return "".join("  evaluate_steps::outward%d(mb_, q, opt, out, %d, ws.Mk%d, ws.gen%d);\n" % (k, k, k, k) for k in ks)


def _inward_calls(pairs):
    return "".join("  evaluate_steps::inward%d(out, %d, ws.Mk%d, ws.gen%d, ws.Mk%d, ws.gen%d, {{%d}});\n"
                   % (k, k, k, k, p, p, k) for k, p in pairs)


class ShareSteps(unittest.TestCase):
    def test_equal_steps_up_to_their_locals_and_index_share(self):
        text = _outward(1, "R1") + _outward(2, "R2") + _calls([1, 2])
        out, shared = share.share_steps(text, {}, {}, {1: None, 2: None})
        self.assertEqual(shared, {("outward", 2): 1})
        self.assertNotIn("void outward2(", out)
        self.assertIn("evaluate_steps::outward1(mb_, q, opt, out, 2, ws.Mk2, ws.gen2);", out)
        # The kept step reads its own entries through k; an index that is not a body's stays.
        self.assertIn("kin.R_WB[k](0, 1)", out)
        self.assertIn("kin.u[3]", out)

    def test_a_step_that_reads_more_keeps_its_own_function(self):
        text = _outward(1, "R1") + _outward(2, "R2", " + kin.w_WB[0](0)") + _calls([1, 2])
        out, shared = share.share_steps(text, {}, {}, {1: None, 2: None})
        self.assertEqual(shared, {})
        self.assertIn("void outward2(", out)
        self.assertIn("evaluate_steps::outward2(mb_, q, opt, out, 2,", out)
        # Each runs only its own body: the own index is a number again.
        self.assertIn("kin.R_WB[2](0, 1)", out)
        self.assertNotIn("kin.R_WB[k]", out)

    def test_a_step_only_its_body_runs_gets_its_offsets_back_as_numbers(self):
        step = ("template <class T>\nvoid outward1(const MultibodyModel& mb_, const T* q, const EvalOptions& opt, "
                "DynamicsT<T>& out, const int k, Mat& Mk, Vec& gen, const int modal_coord, const int modal_speed) {\n"
                "  const Map eta(q + modal_coord);\n"
                "  out.F.template segment<2>(modal_speed) -= g;\n"
                "}\n")
        out, shared = share.share_steps(step + "  evaluate_steps::outward1(mb_, q, opt, out, 1, ws.Mk1, ws.gen1, 12, 17);\n",
                                        {}, {}, {1: (12, 17)})
        self.assertEqual(shared, {})
        self.assertIn("eta(q + 12);", out)
        self.assertIn("segment<2>(17)", out)
        self.assertIn("const int modal_coord, const int modal_speed) {", out)  # the signature as it was

    def test_another_bodys_entry_is_not_taken_for_the_own_one(self):
        # Body 2 reading body 1's rotation is not body 1 reading its own.
        text = _outward(1, "R1") + _outward(2, "R2").replace("kin.R_WB[2]", "kin.R_WB[1]") + _calls([1, 2])
        _, shared = share.share_steps(text, {}, {}, {1: None, 2: None})
        self.assertEqual(shared, {})

    def test_inward_steps_share_through_their_and_their_parents_workspace(self):
        text = _inward(3, 2, "a") + _inward(2, 1, "b") + _inward_calls([(3, 2), (2, 1)])
        out, shared = share.share_steps(text, {3: 2, 2: 1}, {3: [3], 2: [2]}, {})
        self.assertEqual(shared, {("inward", 2): 3})
        self.assertIn("Mkp(0, 0) += ", out)
        self.assertIn("evaluate_steps::inward3(out, 2, ws.Mk2, ws.gen2, ws.Mk1, ws.gen1, {{2}});", out)
        self.assertNotIn("ws.Mk", out.split("evaluate_steps")[0])

    def test_an_inward_step_into_another_workspace_keeps_its_own(self):
        text = _inward(3, 2, "a") + _inward(2, 1, "b").replace("ws.Mk1(0, 0) +=", "ws.Mk0(0, 0) +=") \
            + _inward_calls([(3, 2), (2, 1)])
        out, shared = share.share_steps(text, {3: 2, 2: 1}, {3: [3], 2: [2]}, {})
        self.assertEqual(shared, {})
        # Its own speeds as the numbers its call passes.
        self.assertIn("out.B(2, 2) = ", out)
        self.assertIn("out.B(3, 3) = ", out)


@unittest.skipUnless(have_tool(), "kanegen-export not built (ctest sets KANEGEN_EXPORT)")
class SharedInTheTestChain(unittest.TestCase):
    """The test chain of equal flexible links shares its steps, so that tests/test_generated.cpp's
    comparison with the generic engine (and test_jacobian.cpp's) runs shared code."""

    def test_equal_links_share(self):
        from kanegen_gen.export import export_model
        from kanegen_gen.generate import kinematics_context, step_arguments
        from kanegen_gen.model import from_json
        model = from_json(export_model(FLEXIBLE_CHAIN, export_tool(), None))
        # Links 4 and 5 run link 3's outward step, link 3 link 4's inward one (the numbers are 0-based).
        ctx = kinematics_context(model, "auto")
        text = emit.render("dynamics_impl.hpp.j2", ctx=ctx, model=model, ident="flexible_chain", n=len(model.bodies))
        _, shared = share.share_steps(text, *step_arguments(ctx.dyn))
        self.assertEqual(shared, {("outward", 3): 2, ("outward", 4): 2, ("inward", 2): 3})


if __name__ == "__main__":
    unittest.main()
