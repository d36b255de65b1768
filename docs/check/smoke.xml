<?xml version='1.0' encoding='utf-8'?>
<testsuites name="vehiclemag check">
  <testsuite name="smoke" tests="52" failures="17" errors="0" time="3012.756">
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::paper" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.40, heading_p95_deg=3.87, heading_max_deg=6.09, crlb_ratio=4.66, hard_iron_error_uT=0.54, soft_iron_error_uT=0.33, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::ellipse" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.25, heading_p95_deg=3.83, heading_max_deg=5.48, crlb_ratio=4.37, hard_iron_error_uT=0.37, soft_iron_error_uT=1.01, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::ellipse_algebraic" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.23, heading_p95_deg=3.79, heading_max_deg=5.44, crlb_ratio=4.33, hard_iron_error_uT=0.37, soft_iron_error_uT=0.97, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::ellipsoid" time="125.859">
      <failure message="dashboard-town[seed=1]::ellipsoid: refused: readings are nearly planar (principal spreads 10.43, 8.88, 0.19 µT; ratio 0.019 &lt; 0.2): a 3D ellipsoid is not determined by yaw-only data; use a 2D or magnitude/GNSS-constrained method; tilt range 1.8° from the mean gravity direction" type="threshold">refused: readings are nearly planar (principal spreads 10.43, 8.88, 0.19 µT; ratio 0.019 &lt; 0.2): a 3D ellipsoid is not determined by yaw-only data; use a 2D or magnitude/GNSS-constrained method; tilt range 1.8° from the mean gravity direction</failure>
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::magnitude" time="125.859">
      <system-out>status=ok, heading_rmse_deg=1.15, heading_p95_deg=2.12, heading_max_deg=4.07, crlb_ratio=2.24, hard_iron_error_uT=0.63, soft_iron_error_uT=0.94, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::gnss_aided" time="125.859">
      <failure message="dashboard-town[seed=1]::gnss_aided: heading_rmse_deg = 3.51 &gt; 3" type="threshold">heading_rmse_deg = 3.51 &gt; 3</failure>
      <system-out>status=ok, heading_rmse_deg=3.51, heading_p95_deg=4.91, heading_max_deg=6.16, crlb_ratio=6.83, hard_iron_error_uT=0.36, soft_iron_error_uT=0.96, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::gnss_aligned" time="125.859">
      <system-out>status=ok, heading_rmse_deg=0.81, heading_p95_deg=1.61, heading_max_deg=3.28, crlb_ratio=1.53, hard_iron_error_uT=0.36, soft_iron_error_uT=0.95, crlb_heading_rmse_deg=0.53</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::gyro_aligned" time="125.859">
      <system-out>status=ok, heading_rmse_deg=0.60, heading_p95_deg=1.19, heading_max_deg=2.51, crlb_ratio=1.14, hard_iron_error_uT=0.25, soft_iron_error_uT=0.17, crlb_heading_rmse_deg=0.53</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::online" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.22, heading_p95_deg=3.90, heading_max_deg=5.46, crlb_ratio=4.32, hard_iron_error_uT=0.40, soft_iron_error_uT=1.00, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::peer:magyc_ellipsoid" time="125.859">
      <failure message="dashboard-town[seed=1]::peer:magyc_ellipsoid: heading_rmse_deg = 31.2 &gt; 3; heading_p95_deg = 49 &gt; 6" type="threshold">heading_rmse_deg = 31.2 &gt; 3
heading_p95_deg = 49 &gt; 6</failure>
      <system-out>status=ok, heading_rmse_deg=31.16, heading_p95_deg=49.00, heading_max_deg=54.83, crlb_ratio=60.58, hard_iron_error_uT=45.89, soft_iron_error_uT=132.68, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::peer:magyc_sphere" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.56, heading_p95_deg=5.25, heading_max_deg=8.60, crlb_ratio=4.98, hard_iron_error_uT=24.48, soft_iron_error_uT=7.74, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::peer:magyc_ls" time="125.859">
      <failure message="dashboard-town[seed=1]::peer:magyc_ls: heading_rmse_deg = 22.9 &gt; 3; heading_p95_deg = 31.1 &gt; 6" type="threshold">heading_rmse_deg = 22.9 &gt; 3
heading_p95_deg = 31.1 &gt; 6</failure>
      <system-out>status=ok, heading_rmse_deg=22.93, heading_p95_deg=31.05, heading_max_deg=35.19, crlb_ratio=44.57, hard_iron_error_uT=47.51, soft_iron_error_uT=7.72, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=1]::peer:lsq_ellipse" time="125.859">
      <system-out>status=ok, heading_rmse_deg=2.42, heading_p95_deg=4.96, heading_max_deg=9.78, crlb_ratio=4.71, hard_iron_error_uT=94.65, soft_iron_error_uT=7.24, crlb_heading_rmse_deg=0.51</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::paper" time="44.573">
      <failure message="dashboard-town[seed=2]::paper: heading_rmse_deg = 3.4 &gt; 3" type="threshold">heading_rmse_deg = 3.4 &gt; 3</failure>
      <system-out>status=flagged, heading_rmse_deg=3.40, heading_p95_deg=5.95, heading_max_deg=7.82, crlb_ratio=6.78, hard_iron_error_uT=0.37, soft_iron_error_uT=0.35, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::ellipse" time="44.573">
      <system-out>status=flagged, heading_rmse_deg=2.69, heading_p95_deg=4.76, heading_max_deg=6.36, crlb_ratio=5.37, hard_iron_error_uT=0.21, soft_iron_error_uT=0.75, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::ellipse_algebraic" time="44.573">
      <system-out>status=flagged, heading_rmse_deg=2.68, heading_p95_deg=4.77, heading_max_deg=6.38, crlb_ratio=5.34, hard_iron_error_uT=0.21, soft_iron_error_uT=0.71, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::ellipsoid" time="44.573">
      <failure message="dashboard-town[seed=2]::ellipsoid: refused: readings are nearly planar (principal spreads 11.41, 8.06, 0.17 µT; ratio 0.015 &lt; 0.2): a 3D ellipsoid is not determined by yaw-only data; use a 2D or magnitude/GNSS-constrained method; tilt range 1.2° from the mean gravity direction" type="threshold">refused: readings are nearly planar (principal spreads 11.41, 8.06, 0.17 µT; ratio 0.015 &lt; 0.2): a 3D ellipsoid is not determined by yaw-only data; use a 2D or magnitude/GNSS-constrained method; tilt range 1.2° from the mean gravity direction</failure>
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::magnitude" time="44.573">
      <system-out>status=flagged, heading_rmse_deg=0.91, heading_p95_deg=1.70, heading_max_deg=3.03, crlb_ratio=1.81, hard_iron_error_uT=1.07, soft_iron_error_uT=0.68, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::gnss_aided" time="44.573">
      <system-out>status=flagged, heading_rmse_deg=2.07, heading_p95_deg=3.30, heading_max_deg=4.68, crlb_ratio=4.14, hard_iron_error_uT=0.17, soft_iron_error_uT=0.75, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::gnss_aligned" time="44.573">
      <system-out>status=flagged, heading_rmse_deg=0.85, heading_p95_deg=1.53, heading_max_deg=2.75, crlb_ratio=1.61, hard_iron_error_uT=0.20, soft_iron_error_uT=0.97, crlb_heading_rmse_deg=0.53</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::gyro_aligned" time="44.573">
      <system-out>status=ok, heading_rmse_deg=1.13, heading_p95_deg=2.03, heading_max_deg=3.25, crlb_ratio=2.15, hard_iron_error_uT=0.19, soft_iron_error_uT=0.68, crlb_heading_rmse_deg=0.53</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::online" time="44.573">
      <failure message="dashboard-town[seed=2]::online: refused: heading coverage 44% of 10° bins &lt; 70%" type="threshold">refused: heading coverage 44% of 10° bins &lt; 70%</failure>
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::peer:magyc_ellipsoid" time="44.573">
      <failure message="dashboard-town[seed=2]::peer:magyc_ellipsoid: heading_rmse_deg = 41.7 &gt; 3; heading_p95_deg = 69.6 &gt; 6" type="threshold">heading_rmse_deg = 41.7 &gt; 3
heading_p95_deg = 69.6 &gt; 6</failure>
      <system-out>status=ok, heading_rmse_deg=41.71, heading_p95_deg=69.61, heading_max_deg=75.53, crlb_ratio=83.20, hard_iron_error_uT=46.38, soft_iron_error_uT=132.78, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::peer:magyc_sphere" time="44.573">
      <system-out>status=ok, heading_rmse_deg=2.77, heading_p95_deg=4.37, heading_max_deg=6.47, crlb_ratio=5.53, hard_iron_error_uT=35.42, soft_iron_error_uT=7.52, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::peer:magyc_ls" time="44.573">
      <failure message="dashboard-town[seed=2]::peer:magyc_ls: heading_rmse_deg = 67.7 &gt; 3; heading_p95_deg = 110 &gt; 6" type="threshold">heading_rmse_deg = 67.7 &gt; 3
heading_p95_deg = 110 &gt; 6</failure>
      <system-out>status=ok, heading_rmse_deg=67.73, heading_p95_deg=110.04, heading_max_deg=179.99, crlb_ratio=135.10, hard_iron_error_uT=30.23, soft_iron_error_uT=9.62, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.dashboard-town" name="dashboard-town[seed=2]::peer:lsq_ellipse" time="44.573">
      <system-out>status=ok, heading_rmse_deg=1.78, heading_p95_deg=3.38, heading_max_deg=7.70, crlb_ratio=3.56, hard_iron_error_uT=109.27, soft_iron_error_uT=5.32, crlb_heading_rmse_deg=0.50</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::paper" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::ellipse" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::ellipse_algebraic" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::ellipsoid" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::magnitude" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::gnss_aided" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::gnss_aligned" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::gyro_aligned" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::online" time="30.704">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::peer:magyc_ellipsoid" time="30.704">
      <failure message="too-short-to-calibrate[seed=1]::peer:magyc_ellipsoid: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=105.84, heading_p95_deg=177.34, heading_max_deg=179.77, crlb_ratio=0.00, hard_iron_error_uT=48.02, soft_iron_error_uT=12.56, crlb_heading_rmse_deg=209623.57</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::peer:magyc_sphere" time="30.704">
      <failure message="too-short-to-calibrate[seed=1]::peer:magyc_sphere: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=105.32, heading_p95_deg=176.37, heading_max_deg=177.27, crlb_ratio=0.00, hard_iron_error_uT=48.02, soft_iron_error_uT=7.74, crlb_heading_rmse_deg=209623.57</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::peer:magyc_ls" time="30.704">
      <failure message="too-short-to-calibrate[seed=1]::peer:magyc_ls: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=77.11, heading_p95_deg=77.32, heading_max_deg=77.58, crlb_ratio=0.00, hard_iron_error_uT=110.11, soft_iron_error_uT=8.72, crlb_heading_rmse_deg=209623.57</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=1]::peer:lsq_ellipse" time="30.704">
      <failure message="too-short-to-calibrate[seed=1]::peer:lsq_ellipse: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=146.40, heading_p95_deg=177.32, heading_max_deg=179.99, crlb_ratio=0.00, hard_iron_error_uT=96.59, soft_iron_error_uT=8.78, crlb_heading_rmse_deg=209623.57</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::paper" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::ellipse" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::ellipse_algebraic" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::ellipsoid" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::magnitude" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::gnss_aided" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::gnss_aligned" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::gyro_aligned" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::online" time="30.614">
      <system-out>status=refused, heading_rmse_deg=-, heading_p95_deg=-, heading_max_deg=-, crlb_ratio=-, hard_iron_error_uT=-, soft_iron_error_uT=-, crlb_heading_rmse_deg=-</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::peer:magyc_ellipsoid" time="30.614">
      <failure message="too-short-to-calibrate[seed=2]::peer:magyc_ellipsoid: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=107.48, heading_p95_deg=177.08, heading_max_deg=178.00, crlb_ratio=0.00, hard_iron_error_uT=48.64, soft_iron_error_uT=9.86, crlb_heading_rmse_deg=76173.77</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::peer:magyc_sphere" time="30.614">
      <failure message="too-short-to-calibrate[seed=2]::peer:magyc_sphere: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=108.60, heading_p95_deg=177.75, heading_max_deg=179.09, crlb_ratio=0.00, hard_iron_error_uT=48.64, soft_iron_error_uT=7.52, crlb_heading_rmse_deg=76173.77</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::peer:magyc_ls" time="30.614">
      <failure message="too-short-to-calibrate[seed=2]::peer:magyc_ls: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=143.16, heading_p95_deg=143.21, heading_max_deg=143.25, crlb_ratio=0.00, hard_iron_error_uT=536.81, soft_iron_error_uT=7.83, crlb_heading_rmse_deg=76173.77</system-out>
    </testcase>
    <testcase classname="smoke.too-short-to-calibrate" name="too-short-to-calibrate[seed=2]::peer:lsq_ellipse" time="30.614">
      <failure message="too-short-to-calibrate[seed=2]::peer:lsq_ellipse: must refuse, but status is 'ok'" type="threshold">must refuse, but status is 'ok'</failure>
      <system-out>status=ok, heading_rmse_deg=25.95, heading_p95_deg=50.02, heading_max_deg=79.42, crlb_ratio=0.00, hard_iron_error_uT=109.80, soft_iron_error_uT=34.98, crlb_heading_rmse_deg=76173.77</system-out>
    </testcase>
  </testsuite>
</testsuites>