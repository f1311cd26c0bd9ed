<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP">
<context>
    <name>Parameters</name>
    <message>
        <source>Steady gaze</source>
        <translation>視線の安定</translation>
    </message>
    <message>
        <source>Window t0</source>
        <translation>窓 t0</translation>
    </message>
    <message>
        <source>Yaw threshold</source>
        <translation>ヨーのしきい値</translation>
    </message>
    <message>
        <source>Pitch threshold</source>
        <translation>ピッチのしきい値</translation>
    </message>
    <message>
        <source>Zero-disparity filter</source>
        <translation>ゼロ視差フィルター</translation>
    </message>
    <message>
        <source>Fovea radius at 320 px</source>
        <translation>中心窩半径 (幅 320 px 時)</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>探索</translation>
    </message>
    <message>
        <source>Stepping search from</source>
        <translation>ステップ探索の開始</translation>
    </message>
    <message>
        <source>Stepping search to</source>
        <translation>ステップ探索の終了</translation>
    </message>
    <message>
        <source>Step along the line</source>
        <translation>視線方向の刻み</translation>
    </message>
    <message>
        <source>Fast search from</source>
        <translation>高速探索の開始</translation>
    </message>
    <message>
        <source>Fast search to</source>
        <translation>高速探索の終了</translation>
    </message>
    <message>
        <source>Show the object for</source>
        <translation>対象物の提示時間</translation>
    </message>
    <message>
        <source>Settle timeout</source>
        <translation>整定タイムアウト</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>制御</translation>
    </message>
    <message>
        <source>Watchdog</source>
        <translation>ウォッチドッグ</translation>
    </message>
    <message>
        <source>Joint limit margin</source>
        <translation>関節限界の余裕</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>注意獲得</translation>
    </message>
    <message>
        <source>Attention after</source>
        <translation>注意獲得までの時間</translation>
    </message>
    <message>
        <source>Person lost after</source>
        <translation>人物消失の判定時間</translation>
    </message>
    <message>
        <source>Particle noise w at 320 px</source>
        <translation>粒子ノイズ w(320 px 時)</translation>
    </message>
    <message>
        <source>Presence threshold p_o</source>
        <translation>存在しきい値 p_o</translation>
    </message>
    <message>
        <source>Keep tracking down to p_o</source>
        <translation>追跡継続の下限 p_o</translation>
    </message>
    <message>
        <source>Ego-motion gain k_v</source>
        <translation>自己運動補償ゲイン k_v</translation>
    </message>
    <message>
        <source>Pan/tilt gain</source>
        <translation>パン/チルトゲイン</translation>
    </message>
    <message>
        <source>Aim ahead by</source>
        <translation>先読み時間</translation>
    </message>
    <message>
        <source>Kalman process noise</source>
        <translation>カルマン過程ノイズ</translation>
    </message>
    <message>
        <source>Same fixation within</source>
        <translation>同じ注視とみなす範囲</translation>
    </message>
    <message>
        <source>Still skin is background from p_s</source>
        <translation>静止した肌を背景とみなす p_s の下限</translation>
    </message>
</context>
<context>
    <name>ag::AttentionPlot</name>
    <message>
        <source>Attention: p_o of the particle filters</source>
        <translation>注意獲得: パーティクルフィルタの p_o</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>p_o</source>
        <translation>p_o</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>しきい値</translation>
    </message>
    <message>
        <source>tracking</source>
        <translation>追跡中</translation>
    </message>
</context>
<context>
    <name>ag::BehaviourPanel</name>
    <message>
        <source>Idle</source>
        <translation>待機</translation>
    </message>
    <message>
        <source>Tracking the head</source>
        <translation>頭部を追跡中</translation>
    </message>
    <message>
        <source>Waiting for a steady gaze</source>
        <translation>視線の安定を待機中</translation>
    </message>
    <message>
        <source>Moving to the gaze line</source>
        <translation>視線へ移動中</translation>
    </message>
    <message>
        <source>Searching the gaze line</source>
        <translation>視線に沿って探索中</translation>
    </message>
    <message>
        <source>Showing the object</source>
        <translation>対象物を提示中</translation>
    </message>
    <message>
        <source>Returning to the face</source>
        <translation>顔に戻っています</translation>
    </message>
    <message>
        <source>state: %1</source>
        <translation>状態: %1</translation>
    </message>
    <message>
        <source>steady gaze</source>
        <translation>視線が安定</translation>
    </message>
    <message>
        <source>gaze no longer steady</source>
        <translation>視線が不安定に</translation>
    </message>
    <message>
        <source>motion onset</source>
        <translation>動作開始</translation>
    </message>
    <message>
        <source>motion done</source>
        <translation>動作完了</translation>
    </message>
    <message>
        <source>search started</source>
        <translation>探索開始</translation>
    </message>
    <message>
        <source>object found</source>
        <translation>対象物を発見</translation>
    </message>
    <message>
        <source>joint limit</source>
        <translation>関節の限界</translation>
    </message>
    <message>
        <source>watchdog: holding</source>
        <translation>ウォッチドッグ: 位置を保持</translation>
    </message>
    <message>
        <source>settle timeout</source>
        <translation>整定タイムアウト</translation>
    </message>
    <message>
        <source>manual control</source>
        <translation>手動操作</translation>
    </message>
    <message>
        <source>behaviour in control</source>
        <translation>行動制御に復帰</translation>
    </message>
    <message>
        <source>motors stopped</source>
        <translation>モーター停止</translation>
    </message>
    <message>
        <source>error</source>
        <translation>エラー</translation>
    </message>
    <message>
        <source>t (s)</source>
        <translation>t (秒)</translation>
    </message>
    <message>
        <source>event</source>
        <translation>イベント</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>詳細</translation>
    </message>
    <message>
        <source>Gaining attention</source>
        <translation>注意を向けています</translation>
    </message>
    <message>
        <source>Tracking the person</source>
        <translation>人物を追跡中</translation>
    </message>
    <message>
        <source>attention: a person</source>
        <translation>注意: 人物を検出</translation>
    </message>
    <message>
        <source>person lost</source>
        <translation>人物を見失いました</translation>
    </message>
    <message>
        <source>gaze measurements lost</source>
        <translation>視線計測が途絶えました</translation>
    </message>
    <message>
        <source>search skipped</source>
        <translation>探索を省略</translation>
    </message>
    <message>
        <source>candidates checked</source>
        <translation>候補を確認</translation>
    </message>
    <message>
        <source>motors disconnected</source>
        <translation>モーター切断</translation>
    </message>
    <message>
        <source>motor fault</source>
        <translation>モーター故障</translation>
    </message>
    <message>
        <source>motors answering again</source>
        <translation>モーターが再び応答</translation>
    </message>
    <message>
        <source>motors reconnected</source>
        <translation>モーター再接続</translation>
    </message>
    <message>
        <source>reconnecting failed</source>
        <translation>再接続に失敗</translation>
    </message>
    <message>
        <source>torque on</source>
        <translation>トルクオン</translation>
    </message>
    <message>
        <source>torque off</source>
        <translation>トルクオフ</translation>
    </message>
    <message>
        <source>torque switch failed</source>
        <translation>トルク切替に失敗</translation>
    </message>
    <message>
        <source>bad input</source>
        <translation>不正な入力</translation>
    </message>
    <message>
        <source>no face found</source>
        <translation>顔が見つかりません</translation>
    </message>
    <message>
        <source>only a doubtful face found</source>
        <translation>不確かな顔のみ検出</translation>
    </message>
    <message>
        <source>face too small</source>
        <translation>顔が小さすぎます</translation>
    </message>
    <message>
        <source>stereo match failed</source>
        <translation>ステレオ対応付けに失敗</translation>
    </message>
    <message>
        <source>not a plausible face</source>
        <translation>妥当な顔ではありません</translation>
    </message>
    <message>
        <source>Face: tracked</source>
        <translation>顔: 追跡中</translation>
    </message>
    <message>
        <source>Face: lost, searching</source>
        <translation>顔: 見失い、探索中</translation>
    </message>
    <message>
        <source>Face: no model yet</source>
        <translation>顔: モデルはまだありません</translation>
    </message>
    <message>
        <source>Face: no model yet; a face in view for %1 s, %2 attempts, last: %3</source>
        <translation>顔: モデルはまだありません。顔が映って %1 秒、試行 %2 回、最後: %3</translation>
    </message>
    <message>
        <source>Face: no model yet; no face found in %1 s, %2 attempts</source>
        <translation>顔: モデルはまだありません。%1 秒間顔が見つかりません、試行 %2 回</translation>
    </message>
</context>
<context>
    <name>ag::BoardPage</name>
    <message>
        <source>Board: %1</source>
        <translation>ボード: %1</translation>
    </message>
    <message>
        <source>Zooms: %1</source>
        <translation>ズーム: %1</translation>
    </message>
    <message>
        <source>Stations: %1</source>
        <translation>ステーション: %1</translation>
    </message>
    <message>
        <source>Board</source>
        <translation>ボード</translation>
    </message>
    <message>
        <source>The calibration board, the zooms to calibrate and the board&apos;s stations.</source>
        <translation>キャリブレーションボード、校正するズーム、ボードのステーション。</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>ソース</translation>
    </message>
    <message>
        <source>Zooms</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>Stations</source>
        <translation>ステーション</translation>
    </message>
    <message>
        <source>Zoom sweep steps</source>
        <translation>ズーム掃引のステップ数</translation>
    </message>
    <message>
        <source>chessboard:COLSxROWS:SQUARE_M (inner corners) or charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares)</source>
        <translation>chessboard:列x行:マス_M（内側のコーナー）または charuco:列x行:マス_M:マーカー_M:辞書（マス）</translation>
    </message>
    <message>
        <source>all, or station numbers and ranges such as 0-9,12</source>
        <translation>all、または 0-9,12 のようなステーション番号と範囲</translation>
    </message>
    <message numerus="yes">
        <source>At every station the board stands still while the head steps through the zooms and takes a stereo view at each; at the first station it also sweeps the zoom to find the zoom centre (0: no sweep). The source has %n station(s).</source>
        <translation>
            <numerusform>各ステーションでボードは静止し、ヘッドがズームを順に切り替えて各ズームでステレオビューを撮影します。最初のステーションではズーム中心を求めるためにズームを掃引します（0: 掃引なし）。ソースには %n 個のステーションがあります。</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 (%2 corners): %3 stations x %4 zooms = %5 stereo views</source>
        <translation>%1（コーナー %2 個）: %3 ステーション × %4 ズーム = %5 ステレオビュー</translation>
    </message>
    <message>
        <source>a zoom sweep of %1 steps at station %2</source>
        <translation>ステーション %2 で %1 ステップのズーム掃引</translation>
    </message>
    <message>
        <source>the source&apos;s zoom goes to %1x only</source>
        <translation>ソースのズームは %1x までです</translation>
    </message>
    <message>
        <source>Head-motion stations: %1</source>
        <translation>ヘッド動作ステーション: %1</translation>
    </message>
    <message numerus="yes">
        <source>the head moving through %1 joint states at each of %n station(s)</source>
        <translation>
            <numerusform>%n ステーションそれぞれでヘッドが %1 の関節状態を動きます</numerusform>
        </translation>
    </message>
    <message>
        <source>Head-motion stations</source>
        <translation>ヘッド動作ステーション</translation>
    </message>
    <message>
        <source>none, or the stations at which the board stands still while the head pans, tilts and verges through 45 joint states (the kinematic calibration)</source>
        <translation>none、またはヘッドが 45 の関節状態をパン・チルト・輻輳する間ボードを静止させるステーション(運動学キャリブレーション)</translation>
    </message>
    <message>
        <source>its check at %1 new joint states at %2x</source>
        <translation>%2x の %1 個の新しい関節状態での検証</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationCapturePage</name>
    <message>
        <source>Station %1, zoom %2x: skipped</source>
        <translation>ステーション %1、ズーム %2x: スキップ</translation>
    </message>
    <message>
        <source>Board at station %1</source>
        <translation>ボードはステーション %1</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n corner(s)</source>
        <translation>
            <numerusform>%1: コーナー %n 個</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: no board</source>
        <translation>%1: ボードなし</translation>
    </message>
    <message>
        <source>Board detection: %1 ms for both images</source>
        <translation>ボード検出: 両画像で %1 ms</translation>
    </message>
    <message>
        <source>The board is not found in the %1 image (%2).</source>
        <translation>%1 画像にボードが見つかりません（%2）。</translation>
    </message>
    <message>
        <source>The corners found do not fix the board&apos;s pose: show more of the board.</source>
        <translation>見つかったコーナーではボードの姿勢が決まりません: ボードをもっと見せてください。</translation>
    </message>
    <message>
        <source>This view adds nothing new at this zoom: move or tilt the board.</source>
        <translation>このビューはこのズームで新しい情報を加えません: ボードを動かすか傾けてください。</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: skipped (%3)</source>
        <translation>ステーション %1、ズーム %2x: スキップ（%3）</translation>
    </message>
    <message>
        <source>Station %1, zoom %2x: view taken by hand</source>
        <translation>ステーション %1、ズーム %2x: 手動で撮影</translation>
    </message>
    <message>
        <source>All stations done</source>
        <translation>全ステーション完了</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3): zoom sweep, step %4 of %5 (%6x)</source>
        <translation>ステーション %1（%3 中 %2）: ズーム掃引、%5 中 %4 ステップ（%6x）</translation>
    </message>
    <message>
        <source>Station %1 (%2 of %3), zoom %4x (%5 of %6)</source>
        <translation>ステーション %1（%3 中 %2）、ズーム %4x（%6 中 %5）</translation>
    </message>
    <message>
        <source>Left camera&apos;s coverage at %1x</source>
        <translation>%1x での左カメラのカバー率</translation>
    </message>
    <message numerus="yes">
        <source>All views are taken (%n view(s)). The cameras are being calibrated: press Next.</source>
        <translation>
            <numerusform>すべてのビューを撮影しました（%n ビュー）。カメラを校正中です: 次へを押してください。</numerusform>
        </translation>
    </message>
    <message>
        <source>Put the board at station %1 and hold it still, then press Next station.</source>
        <translation>ボードをステーション %1 に置いて静止させ、次のステーションを押してください。</translation>
    </message>
    <message>
        <source>Hold the board still: the head sweeps the zoom.</source>
        <translation>ボードを静止させてください: ヘッドがズームを掃引します。</translation>
    </message>
    <message>
        <source>Hold the board still: the head takes a view at each zoom.</source>
        <translation>ボードを静止させてください: ヘッドが各ズームでビューを撮影します。</translation>
    </message>
    <message>
        <source>Still missing at this zoom: %1</source>
        <translation>このズームでまだ足りないもの: %1</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>撮影</translation>
    </message>
    <message>
        <source>Show the board to both cameras; the head steps the zoom itself.</source>
        <translation>ボードを両方のカメラに見せてください。ズームはヘッドが自動で切り替えます。</translation>
    </message>
    <message>
        <source>Take the present frame as this station&apos;s view at this zoom</source>
        <translation>現在のフレームをこのズームでのこのステーションのビューとして撮影</translation>
    </message>
    <message>
        <source>Skip zoom</source>
        <translation>ズームをスキップ</translation>
    </message>
    <message>
        <source>Next station</source>
        <translation>次のステーション</translation>
    </message>
    <message>
        <source>The board is at its next place: go on</source>
        <translation>ボードを次の場所に置きました: 続行</translation>
    </message>
    <message>
        <source>Step the stations automatically</source>
        <translation>ステーションを自動で進める</translation>
    </message>
    <message>
        <source>Go on to the next station by itself, and skip a zoom that gives no view (the simulator&apos;s board)</source>
        <translation>自動で次のステーションに進み、ビューが得られないズームをスキップします（シミュレータのボード）</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>%m 中 %v ステップ</translation>
    </message>
    <message>
        <source>Zoom sweep at %1x: the board is not found (%2)</source>
        <translation>ズーム掃引 %1x: ボードが見つかりません（%2）</translation>
    </message>
    <message>
        <source>this capture cannot move the head</source>
        <translation>このキャプチャはヘッドを動かせません</translation>
    </message>
    <message>
        <source>The capture stopped: %1</source>
        <translation>キャプチャが停止しました: %1</translation>
    </message>
    <message>
        <source>Head-motion station %1: joint state %2 of %3 (%4 kept)</source>
        <translation>ヘッド動作ステーション %1: 関節状態 %2 / %3 (%4 件保持)</translation>
    </message>
    <message>
        <source>The capture stopped: %1
Fix it, then press Back and Next to start again.</source>
        <translation>キャプチャが停止しました: %1
問題を直してから「戻る」と「次へ」を押して再開してください。</translation>
    </message>
    <message>
        <source>Put the board about 1 m in front of the head, centred in both images, and hold it still while the head moves (station %1); then press Next station.</source>
        <translation>ボードをヘッドの約 1 m 前、両方の画像の中央に置き、ヘッドが動く間静止させてください (ステーション %1)。その後「次のステーション」を押してください。</translation>
    </message>
    <message>
        <source>Hold the board still: the head pans, tilts and verges through its joint states.</source>
        <translation>ボードを静止させてください: ヘッドが関節状態をパン・チルト・輻輳します。</translation>
    </message>
    <message>
        <source>Station %1, check at %2x, joint state %3</source>
        <translation>ステーション %1、%2x での検証、関節状態 %3</translation>
    </message>
    <message>
        <source>Station %1, joint state %2</source>
        <translation>ステーション %1、関節状態 %2</translation>
    </message>
    <message>
        <source>%1: the head cannot move there (%2)</source>
        <translation>%1: ヘッドはそこへ動けません (%2)</translation>
    </message>
    <message>
        <source>%1: the board is not found in both images</source>
        <translation>%1: 両方の画像でボードが見つかりません</translation>
    </message>
    <message>
        <source>Head-motion station %1: check at %2x, joint state %3 of %4 (%5 kept)</source>
        <translation>ヘッド動作ステーション %1: %2x での検証、関節状態 %3 / %4 (%5 件保持)</translation>
    </message>
    <message>
        <source>Hold the board still: the head checks its kinematics at new joint states and zooms.</source>
        <translation>ボードを静止させてください: ヘッドが新しい関節状態とズームで運動学を検証します。</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationResultsPage</name>
    <message>
        <source>Save the calibration into</source>
        <translation>キャリブレーションの保存先</translation>
    </message>
    <message>
        <source>The left camera&apos;s model is applied to the session.</source>
        <translation>左カメラのモデルをセッションに適用しました。</translation>
    </message>
    <message>
        <source>Nothing to apply.</source>
        <translation>適用するものがありません。</translation>
    </message>
    <message>
        <source>Saved left_camera.yml and right_camera.yml into %1</source>
        <translation>left_camera.yml と right_camera.yml を %1 に保存しました</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>校正中...</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>まだ校正されていません。</translation>
    </message>
    <message numerus="yes">
        <source>Stereo at %1x: baseline %2 m, RMS %3 px over %n pair(s)</source>
        <translation>
            <numerusform>ステレオ %1x: 基線長 %2 m、RMS %3 px（%n ペア）</numerusform>
        </translation>
    </message>
    <message>
        <source>epipolar error %1 px, triangulated square sides within %2 mm</source>
        <translation>エピポーラ誤差 %1 px、三角測量したマスの辺の誤差 %2 mm</translation>
    </message>
    <message>
        <source>No stereo calibration.</source>
        <translation>ステレオ校正なし。</translation>
    </message>
    <message>
        <source>Note: the widest zoom&apos;s views could cover more: %1</source>
        <translation>注: 最も広いズームのビューはさらにカバーできます: %1</translation>
    </message>
    <message>
        <source>Every check passed: the calibration can be saved.</source>
        <translation>すべての検査に合格しました: キャリブレーションを保存できます。</translation>
    </message>
    <message>
        <source>Not saved until these are fixed:</source>
        <translation>次の問題を解決するまで保存できません:</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>The zoom model of each camera and the stereo baseline.</source>
        <translation>各カメラのズームモデルとステレオ基線長。</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>左カメラ</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右カメラ</translation>
    </message>
    <message>
        <source>Focal length f(z)</source>
        <translation>焦点距離 f(z)</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>fx</source>
        <translation>fx</translation>
    </message>
    <message>
        <source>fy</source>
        <translation>fy</translation>
    </message>
    <message>
        <source>fx(z) fit</source>
        <translation>fx(z) フィット</translation>
    </message>
    <message>
        <source>fy(z) fit</source>
        <translation>fy(z) フィット</translation>
    </message>
    <message>
        <source>Radial distortion k1(z)</source>
        <translation>放射歪み k1(z)</translation>
    </message>
    <message>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <source>k1(z) model</source>
        <translation>k1(z) モデル</translation>
    </message>
    <message>
        <source>Residuals of the f(z) fit</source>
        <translation>f(z) フィットの残差</translation>
    </message>
    <message>
        <source>fx residual</source>
        <translation>fx 残差</translation>
    </message>
    <message>
        <source>fy residual</source>
        <translation>fy 残差</translation>
    </message>
    <message>
        <source>ROS camera_info files too</source>
        <translation>ROS の camera_info ファイルも</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <source>left_camera.yml and right_camera.yml (ActiveGaze camera YAML) into a folder</source>
        <translation>left_camera.yml と right_camera.yml（ActiveGaze カメラ YAML）をフォルダへ</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>適用</translation>
    </message>
    <message>
        <source>Use the left camera&apos;s model in the running session</source>
        <translation>実行中のセッションで左カメラのモデルを使用</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>views</source>
        <translation>ビュー数</translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <source>held-out (px)</source>
        <translation>検証用 (px)</translation>
    </message>
    <message>
        <source>A live head takes its camera file from its head file: save, then name the file as calibration.camera there</source>
        <translation>ライブヘッドはカメラファイルをヘッドファイルから読み込みます。保存してから、そのファイルを calibration.camera に指定してください</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: %2 views, RMS %3 px (joint states left out: %4 px, epipolar %5 px), baseline %6 m</source>
        <translation>%1x でのヘッド運動学: %2 ビュー、RMS %3 px (除外した関節状態: %4 px、エピポーラ %5 px)、基線長 %6 m</translation>
    </message>
    <message numerus="yes">
        <source>%1x: %2 px (%n pair(s))</source>
        <translation>
            <numerusform>de</numerusform>
        </translation>
    </message>
    <message>
        <source>%1x: no pair</source>
        <translation>%1x: ペアなし</translation>
    </message>
    <message>
        <source>Epipolar error at new joint states and zooms: %1</source>
        <translation>新しい関節状態とズームでのエピポーラ誤差: %1</translation>
    </message>
</context>
<context>
    <name>ag::CalibrationWizard</name>
    <message>
        <source>tilt the board: skew coverage %1 %</source>
        <translation>ボードを傾けてください: 傾きのカバー率 %1 %</translation>
    </message>
    <message>
        <source>move the board nearer and farther: size coverage %1 %</source>
        <translation>ボードを近づけたり遠ざけたりしてください: サイズのカバー率 %1 %</translation>
    </message>
    <message>
        <source>move the board left and right: x coverage %1 %</source>
        <translation>ボードを左右に動かしてください: x のカバー率 %1 %</translation>
    </message>
    <message>
        <source>move the board up and down: y coverage %1 %</source>
        <translation>ボードを上下に動かしてください: y のカバー率 %1 %</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>カメラの校正</translation>
    </message>
    <message>
        <source>The cameras are not calibrated yet.</source>
        <translation>カメラはまだ校正されていません。</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>左カメラ</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右カメラ</translation>
    </message>
    <message>
        <source>%1: the calibration failed: %2</source>
        <translation>%1: 校正に失敗しました: %2</translation>
    </message>
    <message>
        <source>%1 at zoom %2x</source>
        <translation>%1（ズーム %2x）</translation>
    </message>
    <message>
        <source>%1: only %2 views (at least %3 are needed): take more views</source>
        <translation>%1: ビューが %2 個のみ（最低 %3 個必要）: ビューを追加してください</translation>
    </message>
    <message>
        <source>%1: RMS %2 px is above %3 px (wrong board, or blurred views?)</source>
        <translation>%1: RMS %2 px が %3 px を超えています（ボードの指定違い、またはぼけたビュー？）</translation>
    </message>
    <message>
        <source>%1: views left out of the fit reproject at %2 px: the views do not constrain the camera (add varied views)</source>
        <translation>%1: フィットから除いたビューの再投影誤差が %2 px: ビューがカメラを拘束していません（多様なビューを追加してください）</translation>
    </message>
    <message>
        <source>Stereo: %1</source>
        <translation>ステレオ: %1</translation>
    </message>
    <message>
        <source>Stereo: RMS %1 px is above %2 px (are the left and right views paired?)</source>
        <translation>ステレオ: RMS %1 px が %2 px を超えています（左右のビューは対応していますか？）</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>保存されていません: %1</translation>
    </message>
    <message>
        <source>Head kinematics: no joint state gave the board in both images</source>
        <translation>ヘッド運動学: 両方の画像にボードが写った関節状態がありません</translation>
    </message>
    <message>
        <source>Head kinematics: %1</source>
        <translation>ヘッド運動学: %1</translation>
    </message>
    <message>
        <source>Head kinematics: RMS %1 px is above %2 px (did the board move while the head moved?)</source>
        <translation>ヘッド運動学: RMS %1 px が %2 px を超えています (ヘッドが動く間にボードが動きましたか?)</translation>
    </message>
    <message>
        <source>Head kinematics: no joint states left to check the fit with</source>
        <translation>ヘッド運動学: フィットを確認する関節状態が残っていません</translation>
    </message>
    <message>
        <source>Head kinematics: joint states left out of the fit reproject at %1 px: the joint states do not constrain the head</source>
        <translation>ヘッド運動学: フィットから除外した関節状態の再投影誤差が %1 px です: 関節状態がヘッドを拘束していません</translation>
    </message>
    <message>
        <source>Head kinematics at %1x: the epipolar error at new joint states is %2 px, above %3 px (the zoom model and the kinematics disagree there)</source>
        <translation>%1x でのヘッド運動学: 新しい関節状態でのエピポーラ誤差が %2 px で、%3 px を超えています (そこではズームモデルと運動学が一致しません)</translation>
    </message>
</context>
<context>
    <name>ag::CoverageBars</name>
    <message numerus="yes">
        <source>%n view(s)</source>
        <translation>
            <numerusform>%n ビュー</numerusform>
        </translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>サイズ</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>傾き</translation>
    </message>
</context>
<context>
    <name>ag::DeviceDialog</name>
    <message>
        <source>Refresh</source>
        <translation>更新</translation>
    </message>
    <message>
        <source>Ping servos</source>
        <translation>サーボにping</translation>
    </message>
    <message>
        <source>Move zoom</source>
        <translation>ズームを動かす</translation>
    </message>
    <message>
        <source>Grab frame</source>
        <translation>フレーム取得</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>デバイス</translation>
    </message>
    <message>
        <source>/dev/ttyUSB0, or an emulator&apos;s link</source>
        <translation>/dev/ttyUSB0、またはエミュレータのリンク</translation>
    </message>
    <message>
        <source>/dev/video0, a device index, or a video file</source>
        <translation>/dev/video0、デバイス番号、または動画ファイル</translation>
    </message>
    <message>
        <source>Serial ports (servos, zoom camera)</source>
        <translation>シリアルポート（サーボ、ズームカメラ）</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>ポート</translation>
    </message>
    <message>
        <source>Servo baud rate</source>
        <translation>サーボのボーレート</translation>
    </message>
    <message>
        <source>Servo IDs</source>
        <translation>サーボID</translation>
    </message>
    <message>
        <source>Zoom baud rate</source>
        <translation>ズームのボーレート</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Servo IDs: a list such as 1,2,3,4</source>
        <translation>サーボID：1,2,3,4 のようなリスト</translation>
    </message>
    <message>
        <source>ping servos %1 on %2 at %3 baud</source>
        <translation>%2 の %3 ボーでサーボ %1 にping</translation>
    </message>
    <message>
        <source>move the zoom on %1 at %2 baud</source>
        <translation>%1 の %2 ボーでズームを動かす</translation>
    </message>
    <message>
        <source>grab a frame from %1</source>
        <translation>%1 からフレームを取得</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) and</source>
        <translation>
            <numerusform>シリアルポート %n 個と</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n camera(s) found</source>
        <translation>
            <numerusform>カメラ %n 台が見つかりました</numerusform>
        </translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation>失敗</translation>
    </message>
</context>
<context>
    <name>ag::FaceModelDialog</name>
    <message>
        <source>Right eye, outer corner</source>
        <translation>右目の目尻</translation>
    </message>
    <message>
        <source>Right eye, inner corner</source>
        <translation>右目の目頭</translation>
    </message>
    <message>
        <source>Left eye, inner corner</source>
        <translation>左目の目頭</translation>
    </message>
    <message>
        <source>Left eye, outer corner</source>
        <translation>左目の目尻</translation>
    </message>
    <message>
        <source>Mouth, right corner</source>
        <translation>口の右端</translation>
    </message>
    <message>
        <source>Mouth, left corner</source>
        <translation>口の左端</translation>
    </message>
    <message>
        <source>Save face model</source>
        <translation>顔モデルを保存</translation>
    </message>
    <message>
        <source>Face models (*.yml *.yaml)</source>
        <translation>顔モデル (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>correlation %1</source>
        <translation>相関 %1</translation>
    </message>
    <message>
        <source>no stereo match</source>
        <translation>ステレオ対応なし</translation>
    </message>
    <message>
        <source>%1 of 6 features placed</source>
        <translation>6 個中 %1 個の特徴点を配置</translation>
    </message>
    <message>
        <source>Place all six features first.</source>
        <translation>先に 6 個の特徴点をすべて配置してください。</translation>
    </message>
    <message>
        <source>The model could not be built: %1</source>
        <translation>モデルを作成できません: %1</translation>
    </message>
    <message>
        <source>The model could not be saved: %1</source>
        <translation>モデルを保存できません: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>顔モデル</translation>
    </message>
    <message>
        <source>Click each feature in the left image (drag a point to adjust it). The right image shows its stereo match and correlation.</source>
        <translation>左画像で各特徴点をクリックしてください (点をドラッグして調整できます)。右画像にステレオ対応と相関が表示されます。</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>閉じる</translation>
    </message>
</context>
<context>
    <name>ag::ImageView</name>
    <message>
        <source>No image</source>
        <translation>画像なし</translation>
    </message>
</context>
<context>
    <name>ag::LogPanel</name>
    <message>
        <source>Debug and above</source>
        <translation>デバッグ以上</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>情報以上</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>警告とエラー</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>エラーのみ</translation>
    </message>
</context>
<context>
    <name>ag::MainWindow</name>
    <message>
        <source>Open a scenario</source>
        <translation>シナリオを開く</translation>
    </message>
    <message>
        <source>Scenarios (*.json)</source>
        <translation>シナリオ (*.json)</translation>
    </message>
    <message>
        <source>Open a recording</source>
        <translation>記録を開く</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>%1 を読み込み中 ...</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>開けません</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>%1 を開けませんでした:
%2</translation>
    </message>
    <message>
        <source>Run stopped</source>
        <translation>実行停止</translation>
    </message>
    <message>
        <source>The run stopped with an error; the motors were stopped.
%1</source>
        <translation>エラーにより実行が停止し、モーターを停止しました。
%1</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Two device numbers (0,1), two video files (left.avi,right.avi),
or one side-by-side stream (a file or a device number):</source>
        <translation>デバイス番号 2 つ (0,1)、動画ファイル 2 つ (left.avi,right.avi)、
またはサイドバイサイドのストリーム 1 つ (ファイルかデバイス番号):</translation>
    </message>
    <message>
        <source>loading</source>
        <translation>読み込み中</translation>
    </message>
    <message>
        <source>no run</source>
        <translation>実行なし</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>一時停止中</translation>
    </message>
    <message>
        <source>running</source>
        <translation>実行中</translation>
    </message>
    <message>
        <source>ended</source>
        <translation>終了</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失敗</translation>
    </message>
    <message>
        <source>ActiveGaze</source>
        <translation>ActiveGaze</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>1 コマ</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Run (F5)</source>
        <translation>実行 (F5)</translation>
    </message>
    <message>
        <source>Pause between frames (F6)</source>
        <translation>フレームの間で一時停止 (F6)</translation>
    </message>
    <message>
        <source>One frame (F10)</source>
        <translation>1 フレーム進める (F10)</translation>
    </message>
    <message>
        <source>Stop the motors and pause (Esc)</source>
        <translation>モーターを停止して一時停止 (Esc)</translation>
    </message>
    <message>
        <source>Open scenario...</source>
        <translation>シナリオを開く...</translation>
    </message>
    <message>
        <source>Open recording...</source>
        <translation>記録を開く...</translation>
    </message>
    <message>
        <source>Cameras...</source>
        <translation>カメラ...</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>終了</translation>
    </message>
    <message>
        <source>Reset views</source>
        <translation>表示をリセット</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>実行(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <source> Source: </source>
        <translation> 入力: </translation>
    </message>
    <message>
        <source> Speed: </source>
        <translation> 速度: </translation>
    </message>
    <message>
        <source>as fast as possible</source>
        <translation>最高速</translation>
    </message>
    <message>
        <source>Scenario file...</source>
        <translation>シナリオファイル...</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>記録...</translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation>行動</translation>
    </message>
    <message>
        <source>Motors</source>
        <translation>モーター</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>パラメーター</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>ログ</translation>
    </message>
    <message>
        <source>%1 of %2 s</source>
        <translation>%1 / %2 秒</translation>
    </message>
    <message>
        <source>Steady gaze</source>
        <translation>視線の安定</translation>
    </message>
    <message>
        <source>Attention</source>
        <translation>注意獲得</translation>
    </message>
    <message>
        <source>Face model</source>
        <translation>顔モデル</translation>
    </message>
    <message>
        <source>There is no stereo frame yet.</source>
        <translation>まだステレオ画像がありません。</translation>
    </message>
    <message>
        <source>Face model from this frame...</source>
        <translation>このフレームから顔モデル...</translation>
    </message>
    <message>
        <source>Gaze from the images</source>
        <translation>画像から視線を計測</translation>
    </message>
    <message>
        <source>Track the face and measure the eye gaze in the images instead of using the simulated gaze sensor (reopens the scenario)</source>
        <translation>シミュレートされた視線センサーの代わりに、画像で顔を追跡し視線を計測します（シナリオを開き直します）</translation>
    </message>
    <message>
        <source>Open a head file</source>
        <translation>ヘッドファイルを開く</translation>
    </message>
    <message>
        <source>Head files (*.yml *.yaml)</source>
        <translation>ヘッドファイル (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>motors</source>
        <translation>モーター</translation>
    </message>
    <message>
        <source>zoom</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>Open head...</source>
        <translation>ヘッドを開く...</translation>
    </message>
    <message>
        <source>A live session on a real head: its cameras, motors and zoom</source>
        <translation>実機ヘッドでのライブセッション：カメラ、モーター、ズーム</translation>
    </message>
    <message>
        <source>Devices...</source>
        <translation>デバイス...</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s) recorded into %1</source>
        <translation>
            <numerusform>%n フレームを %1 に記録</numerusform>
        </translation>
    </message>
    <message>
        <source>Record into a folder</source>
        <translation>フォルダーに記録</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>記録</translation>
    </message>
    <message>
        <source>%1 already holds a recording. Replace it?</source>
        <translation>%1 には既に記録があります。置き換えますか？</translation>
    </message>
    <message>
        <source>Cannot record into %1:
%2</source>
        <translation>%1 に記録できません：
%2</translation>
    </message>
    <message>
        <source>Record the run into a folder (frames, telemetry, gaze); replay it with Open recording...</source>
        <translation>実行をフォルダーに記録（フレーム、テレメトリ、視線）；記録を開く...で再生</translation>
    </message>
    <message>
        <source>Calibrate cameras</source>
        <translation>カメラの校正</translation>
    </message>
    <message>
        <source>The calibration scenario could not be opened:
%1</source>
        <translation>キャリブレーションシナリオを開けませんでした:
%1</translation>
    </message>
    <message>
        <source>the simulated head (%1)</source>
        <translation>シミュレートされたヘッド（%1）</translation>
    </message>
    <message>
        <source>Calibrated camera applied</source>
        <translation>校正済みカメラを適用しました</translation>
    </message>
    <message>
        <source>Calibrate cameras...</source>
        <translation>カメラの校正...</translation>
    </message>
    <message>
        <source>The camera and zoom calibration wizard</source>
        <translation>カメラとズームのキャリブレーションウィザード</translation>
    </message>
    <message>
        <source>Engine camera file</source>
        <translation>エンジンのカメラファイル</translation>
    </message>
    <message>
        <source>Camera models (*.yml *.yaml)</source>
        <translation>カメラモデル (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Head kinematics file</source>
        <translation>ヘッドのキネマティクスファイル</translation>
    </message>
    <message>
        <source>Head kinematics (*.yml *.yaml)</source>
        <translation>ヘッドのキネマティクス (*.yml *.yaml)</translation>
    </message>
    <message>
        <source>Engine camera file...</source>
        <translation>エンジンのカメラファイル...</translation>
    </message>
    <message>
        <source>The camera model the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s camera)</source>
        <translation>シナリオと再生でエンジンが使うカメラモデル（シミュレータはシナリオのカメラのまま）</translation>
    </message>
    <message>
        <source>Head kinematics file...</source>
        <translation>ヘッドのキネマティクスファイル...</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in scenarios and replays (the simulator keeps the scenario&apos;s head)</source>
        <translation>シナリオと再生でエンジンが使うヘッドの幾何（シミュレータはシナリオのヘッドのまま）</translation>
    </message>
    <message>
        <source>Use the scenario&apos;s own camera and head</source>
        <translation>シナリオ自身のカメラとヘッドを使う</translation>
    </message>
    <message>
        <source>%1 cannot be used; nothing was changed:
%2</source>
        <translation>%1 は使えません。何も変更していません:
%2</translation>
    </message>
    <message>
        <source>This does not fit the session open; nothing was changed:
%1</source>
        <translation>開いているセッションに合いません。何も変更していません:
%1</translation>
    </message>
    <message>
        <source>default</source>
        <translation>既定</translation>
    </message>
    <message>
        <source>A live head works with the files its head file names</source>
        <translation>実機のヘッドはヘッドファイルに書かれたファイルを使います</translation>
    </message>
    <message>
        <source>scenario</source>
        <translation>シナリオ</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>記録</translation>
    </message>
    <message>
        <source>calibration wizard (unsaved)</source>
        <translation>校正ウィザード（未保存）</translation>
    </message>
    <message>
        <source>given</source>
        <translation>指定済み</translation>
    </message>
    <message>
        <source>The camera model and head geometry the engine works with; the simulator keeps the scenario&apos;s own (File &gt; Engine camera file..., Head kinematics file...)</source>
        <translation>エンジンが使うカメラモデルとヘッドの幾何。シミュレータはシナリオ自身のものを使います（ファイル &gt; エンジンのカメラファイル...、ヘッドのキネマティクスファイル...）</translation>
    </message>
    <message>
        <source>camera: %1</source>
        <translation>カメラ: %1</translation>
    </message>
    <message>
        <source>kinematics: %1</source>
        <translation>キネマティクス: %1</translation>
    </message>
    <message>
        <source>The head could not be opened for calibration:
%1</source>
        <translation>キャリブレーションのためにヘッドを開けませんでした:
%1</translation>
    </message>
    <message>
        <source>the live head %1 (%2)</source>
        <translation>ライブヘッド %1 (%2)</translation>
    </message>
    <message>
        <source>right camera: %1</source>
        <translation>右カメラ: %1</translation>
    </message>
    <message>
        <source>ROS 2: domain %1</source>
        <translation>ROS 2: ドメイン %1</translation>
    </message>
    <message>
        <source>ROS 2 off: %1</source>
        <translation>ROS 2 オフ: %1</translation>
    </message>
    <message>
        <source>Publish on ROS 2</source>
        <translation>ROS 2 に配信</translation>
    </message>
    <message>
        <source>Publish the joint states, images, poses, markers, state and events on ROS 2 topics and take look_at, stop and resume commands (reopens the scenario)</source>
        <translation>関節状態・画像・姿勢・マーカー・状態・イベントを ROS 2 トピックに配信し、look_at・stop・resume コマンドを受け付けます（シナリオを開き直します）</translation>
    </message>
</context>
<context>
    <name>ag::MotorPanel</name>
    <message>
        <source>Pan</source>
        <translation>パン</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>チルト</translation>
    </message>
    <message>
        <source>Left vergence</source>
        <translation>左輻輳</translation>
    </message>
    <message>
        <source>Right vergence</source>
        <translation>右輻輳</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>ズーム</translation>
    </message>
    <message>
        <source>Jog step</source>
        <translation>ジョグ量</translation>
    </message>
    <message>
        <source>Manual control (suspends the behaviour)</source>
        <translation>手動操作 (行動を中断)</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>原点へ</translation>
    </message>
    <message>
        <source>Stop motors</source>
        <translation>モーター停止</translation>
    </message>
    <message>
        <source>Torque on (off: the joints are free to move by hand)</source>
        <translation>トルクオン（オフ：関節を手で動かせる）</translation>
    </message>
    <message>
        <source>Reconnect motors</source>
        <translation>モーターを再接続</translation>
    </message>
</context>
<context>
    <name>ag::NccPlot</name>
    <message>
        <source>Fovea NCC over time</source>
        <translation>中心窩 NCC の時間変化</translation>
    </message>
    <message>
        <source>NCC along the gaze line</source>
        <translation>視線に沿った NCC</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>NCC</source>
        <translation>NCC</translation>
    </message>
    <message>
        <source>distance from the person (m)</source>
        <translation>人からの距離 (m)</translation>
    </message>
</context>
<context>
    <name>ag::ParameterPanel</name>
    <message>
        <source>Not applied: %1</source>
        <translation>適用されません: %1</translation>
    </message>
    <message>
        <source>Applied; used from the next run.</source>
        <translation>適用しました。次の実行から有効です。</translation>
    </message>
    <message>
        <source>Search method</source>
        <translation>探索方法</translation>
    </message>
    <message>
        <source>fast (score from one stereo pair)</source>
        <translation>高速 (1 組のステレオ画像から評価)</translation>
    </message>
    <message>
        <source>stepping (the paper&apos;s, 7.5 mm steps)</source>
        <translation>ステップ (論文の方法、7.5 mm 刻み)</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>適用</translation>
    </message>
    <message>
        <source>Restore defaults</source>
        <translation>既定値に戻す</translation>
    </message>
</context>
<context>
    <name>ag::SceneView</name>
    <message>
        <source>Reset view</source>
        <translation>視点をリセット</translation>
    </message>
    <message>
        <source>Back to the default viewpoint (drag to orbit, wheel to zoom)</source>
        <translation>既定の視点に戻す (ドラッグで回転、ホイールでズーム)</translation>
    </message>
</context>
<context>
    <name>ag::SessionController</name>
    <message>
        <source>scenario %1</source>
        <translation>シナリオ %1</translation>
    </message>
    <message>
        <source>recording %1</source>
        <translation>記録 %1</translation>
    </message>
    <message>
        <source>cameras</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>head %1</source>
        <translation>ヘッド %1</translation>
    </message>
    <message>
        <source>no session is open</source>
        <translation>セッションが開いていません</translation>
    </message>
    <message>
        <source>already recording into %1</source>
        <translation>既に %1 に記録中</translation>
    </message>
    <message>
        <source>a replay is already a recording; record the scenario or the head itself</source>
        <translation>再生は既に記録です；シナリオかヘッド自体を記録してください</translation>
    </message>
    <message>
        <source>%1 is the scenario of this run; record into another folder</source>
        <translation>%1 はこの実行のシナリオです；別のフォルダーに記録してください</translation>
    </message>
</context>
<context>
    <name>ag::SigmaPlot</name>
    <message>
        <source>Steady gaze: running standard deviations</source>
        <translation>視線の安定: 移動標準偏差</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (秒)</translation>
    </message>
    <message>
        <source>sigma (deg)</source>
        <translation>σ (度)</translation>
    </message>
    <message>
        <source>sigma yaw</source>
        <translation>σ ヨー</translation>
    </message>
    <message>
        <source>sigma pitch</source>
        <translation>σ ピッチ</translation>
    </message>
    <message>
        <source>yaw threshold</source>
        <translation>ヨーしきい値</translation>
    </message>
    <message>
        <source>pitch threshold</source>
        <translation>ピッチしきい値</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>安定</translation>
    </message>
</context>
<context>
    <name>ag::StereoView</name>
    <message>
        <source>Left camera</source>
        <translation>左カメラ</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右カメラ</translation>
    </message>
    <message>
        <source>No frame yet</source>
        <translation>まだフレームがありません</translation>
    </message>
    <message>
        <source>t %1 s  frame %2  pan %3°  tilt %4°  vergence %5° / %6°  zoom %7x  grab %8 ms  behaviour %9 ms</source>
        <translation>t %1 秒  フレーム %2  パン %3°  チルト %4°  輻輳 %5° / %6°  ズーム %7x  取得 %8 ms  行動 %9 ms</translation>
    </message>
    <message>
        <source>Camera images</source>
        <translation>カメラ画像</translation>
    </message>
    <message>
        <source>Skin probability p_s</source>
        <translation>肌色確率 p_s</translation>
    </message>
    <message>
        <source>Motion evidence p_m</source>
        <translation>動き証拠 p_m</translation>
    </message>
    <message>
        <source>What the stereo view shows: the camera images or the attention evidence of each camera</source>
        <translation>ステレオビューの表示内容: カメラ画像、または各カメラの注意獲得の証拠</translation>
    </message>
</context>
<context>
    <name>ag::ZoomCentrePage</name>
    <message numerus="yes">
        <source>Calibrating the cameras... %n corner orbit(s) from the zoom sweep.</source>
        <translation>
            <numerusform>カメラを校正中... ズーム掃引からのコーナー軌跡 %n 本。</numerusform>
        </translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>まだ校正されていません。</translation>
    </message>
    <message>
        <source>Zoom centre (%1, %2) px from %3 orbits, RMS %4 px; %5 orbits not used.</source>
        <translation>ズーム中心 (%1, %2) px（軌跡 %3 本から、RMS %4 px）。未使用の軌跡 %5 本。</translation>
    </message>
    <message>
        <source>No zoom sweep: the principal point of the widest zoom&apos;s fit, (%1, %2) px, is used at every zoom.</source>
        <translation>ズーム掃引なし: 最も広いズームのフィットの主点 (%1, %2) px をすべてのズームで使用します。</translation>
    </message>
    <message>
        <source>This camera was not calibrated: %1</source>
        <translation>このカメラは校正されませんでした: %1</translation>
    </message>
    <message>
        <source>Zoom centre</source>
        <translation>ズーム中心</translation>
    </message>
    <message>
        <source>While the zoom sweeps, every board corner moves along a line through the zoom centre.</source>
        <translation>ズーム掃引中、ボードの各コーナーはズーム中心を通る直線上を動きます。</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>左カメラ</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>右カメラ</translation>
    </message>
    <message>
        <source>Corner orbits through the zoom sweep</source>
        <translation>ズーム掃引中のコーナー軌跡</translation>
    </message>
    <message>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <source>corner positions</source>
        <translation>コーナー位置</translation>
    </message>
    <message>
        <source>lines through the centre</source>
        <translation>中心を通る直線</translation>
    </message>
    <message>
        <source>zoom centre</source>
        <translation>ズーム中心</translation>
    </message>
    <message>
        <source>Each orbit&apos;s distance to its line</source>
        <translation>各軌跡の直線からの距離</translation>
    </message>
    <message>
        <source>corner id</source>
        <translation>コーナー ID</translation>
    </message>
    <message>
        <source>RMS residual (px)</source>
        <translation>RMS 残差 (px)</translation>
    </message>
    <message>
        <source>orbit residual</source>
        <translation>軌跡の残差</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>ActiveGaze: the operator GUI for an active stereo head</source>
        <translation>ActiveGaze: 能動ステレオヘッドの操作画面</translation>
    </message>
    <message>
        <source>Run this scenario (JSON).</source>
        <translation>このシナリオを実行 (JSON)。</translation>
    </message>
    <message>
        <source>Replay this recording.</source>
        <translation>この記録を再生。</translation>
    </message>
    <message>
        <source>Save the window here before quitting.</source>
        <translation>終了前にウィンドウをここに保存。</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>指定秒数後に終了。</translation>
    </message>
    <message>
        <source>User interface language: en, de, ja, sv.</source>
        <translation>表示言語: en, de, ja, sv。</translation>
    </message>
    <message>
        <source>Simulation speed (1 = real time, 0 = fastest).</source>
        <translation>シミュレーション速度 (1 = 実時間、0 = 最高速)。</translation>
    </message>
    <message>
        <source>--quit-after needs a number of seconds from 0 to 1000000</source>
        <translation>--quit-after には 0 から 1000000 までの秒数が必要です</translation>
    </message>
    <message>
        <source>--speed needs a number from 0 to 100</source>
        <translation>--speed には 0 から 100 までの数値が必要です</translation>
    </message>
    <message>
        <source>no such scenario file: %1</source>
        <translation>シナリオファイルがありません: %1</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos; (en, de, ja, sv)</source>
        <translation>不明な言語 &apos;%1&apos; (en, de, ja, sv)</translation>
    </message>
    <message>
        <source>--screenshot needs --quit-after</source>
        <translation>--screenshot には --quit-after が必要です</translation>
    </message>
    <message>
        <source>What the stereo view shows: images, skin or motion.</source>
        <translation>ステレオビューの表示: images(画像)、skin(肌色)、motion(動き)。</translation>
    </message>
    <message>
        <source>The plot tab shown: steady or attention.</source>
        <translation>表示するグラフのタブ: steady(注視)または attention(注意獲得)。</translation>
    </message>
    <message>
        <source>--layer must be images, skin or motion</source>
        <translation>--layer は images、skin、motion のいずれかです</translation>
    </message>
    <message>
        <source>--plot must be steady or attention</source>
        <translation>--plot は steady または attention です</translation>
    </message>
    <message>
        <source>Where a scenario&apos;s gaze comes from: simulated (the sensor) or vision (the images).</source>
        <translation>シナリオの視線の取得元: simulated（センサー）または vision（画像）。</translation>
    </message>
    <message>
        <source>--gaze-source must be simulated or vision</source>
        <translation>--gaze-source は simulated または vision でなければなりません</translation>
    </message>
    <message>
        <source>A live session on this head file (its cameras, motors and zoom).</source>
        <translation>このヘッドファイルでライブセッション（カメラ、モーター、ズーム）。</translation>
    </message>
    <message>
        <source>The camera model the engine works with in the scenario or replay (YAML).</source>
        <translation>シナリオまたは再生でエンジンが使うカメラモデル (YAML)。</translation>
    </message>
    <message>
        <source>The head geometry the engine works with in the scenario or replay (YAML).</source>
        <translation>シナリオまたは再生でエンジンが使うヘッドの幾何 (YAML)。</translation>
    </message>
    <message>
        <source>The right camera&apos;s own model, when it differs from --camera&apos;s (YAML).</source>
        <translation>--camera のモデルと異なる場合の右カメラ自身のモデル (YAML)。</translation>
    </message>
    <message>
        <source>--camera, --right-camera and --kinematics are for scenarios and recordings; a head takes its files from its head file</source>
        <translation>--camera、--right-camera と --kinematics はシナリオと記録用です。ヘッドはヘッドファイルのファイルを使います</translation>
    </message>
    <message>
        <source>Publish on ROS 2 topics and take look_at, stop and resume commands (docs/ros2.md; Run &gt; Publish on ROS 2).</source>
        <translation>ROS 2 トピックに配信し、look_at・stop・resume コマンドを受け付けます（docs/ros2.md、実行 &gt; ROS 2 に配信）。</translation>
    </message>
    <message>
        <source>The ROS 2 domain id, 0-232 (default: ROS_DOMAIN_ID, else 0).</source>
        <translation>ROS 2 のドメイン ID、0〜232（既定: ROS_DOMAIN_ID、なければ 0）。</translation>
    </message>
    <message>
        <source>Keep every DDS packet on this machine (loopback, no multicast).</source>
        <translation>すべての DDS パケットをこのマシン内に留めます（ループバック、マルチキャストなし）。</translation>
    </message>
    <message>
        <source>Also publish the stereo images, at most HZ a second.</source>
        <translation>ステレオ画像も配信します（毎秒最大 HZ 回）。</translation>
    </message>
    <message>
        <source>--ros2-domain must be a whole number from 0 to 232</source>
        <translation>--ros2-domain には 0〜232 の整数を指定してください</translation>
    </message>
    <message>
        <source>--ros2-images needs 0 to 1000 Hz</source>
        <translation>--ros2-images には 0〜1000 Hz を指定してください</translation>
    </message>
</context>
</TS>
