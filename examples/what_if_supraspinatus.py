"""What if the supraspinatus is torn? Solve the default abduction with and without it."""
import girdle

model = girdle.load_model("quental2012")
motion = girdle.abduction(model)                      # 13° to 109° in 7 s at 20 Hz
intact = girdle.solve(model, motion)
torn = girdle.solve(model, motion, disabled_segments=["SUPR"])   # SUPR carries no force
dlta = [r.forces[:, r.segment("DLTa")] for r in (intact, torn)]
gh = [r.summary["peak_reaction_BW"]["GH"] for r in (intact, torn)]
for label, r, f, g in (("intact", intact, dlta[0], gh[0]), ("no SUPR", torn, dlta[1], gh[1])):
    print(f"{label:8s} {r.status:8s} peak DLTa {f.max():7.1f} N, peak GH {g:6.1f} % BW")
print(f"change   peak DLTa {dlta[1].max() - dlta[0].max():+.1f} N, peak GH reaction {gh[1] - gh[0]:+.1f} % BW")
t = (dlta[1] - dlta[0]).argmax()    # the peaks are at 109°, where SUPR is idle; mid-range it is not
print(f"largest  DLTa increase {dlta[1][t] - dlta[0][t]:+.1f} N at t = {intact.time[t]:.2f} s")
